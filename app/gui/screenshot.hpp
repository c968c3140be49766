#pragma once
// `waterline --screenshot FILE.png`: waits until the window is shown and its viewport has
// painted, grabs the whole window (the viewport included) and writes the PNG atomically.
#include <QString>

class QWidget;

namespace wl::widgets {
class Viewport;
}

namespace wl::gui {

// Runs the event loop until the viewport has painted at least min_frames frames (or
// timeout_ms passes), then saves window->grab(). Returns an empty string on success,
// else why it failed.
QString saveWindowScreenshot(QWidget* window, widgets::Viewport* viewport, const QString& file,
                             int min_frames = 2, int timeout_ms = 20000);

}  // namespace wl::gui
