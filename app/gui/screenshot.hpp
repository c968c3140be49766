#pragma once
// `waterline --screenshot FILE.png`: waits until the window is shown and its viewport has
// painted, grabs the whole window (the viewport included) and writes the PNG atomically.
// With `--screenshot-viewport` only the 3-D view is saved, cropped to what is drawn.
#include <QImage>
#include <QRect>
#include <QSize>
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

// The same wait, then saves the viewport's own frame buffer (no docks, tool bars or
// window frame), cropped to contentRect() grown by margin_px.
QString saveViewportScreenshot(QWidget* window, widgets::Viewport* viewport, const QString& file,
                               int margin_px = 16, int min_frames = 2, int timeout_ms = 20000);

// The viewport's current picture at size (device pixels), whatever the viewport's own
// size: the viewport is resized to size, renders one frame into its frame buffer and is
// given its old size back before the window repaints, so the screen never shows it. The
// same camera (the view angle spans the height: a wider picture shows more at the sides).
QImage grabViewportAt(widgets::Viewport* viewport, QSize size);

// The smallest rectangle holding every pixel of image that differs from the viewport's
// vertical background gradient (bottom colour at the last row, top colour at the first)
// by more than tolerance in a channel; empty when nothing is drawn.
QRect contentRect(const QImage& image, const QColor& bottom, const QColor& top, int tolerance = 10);

}  // namespace wl::gui
