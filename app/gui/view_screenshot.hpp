#pragma once
// File > Export > Screenshot of the View...: the 3-D view as it is now, saved as a PNG at
// a size the user chooses (ViewScreenshotDialog: width and height in pixels, the view's
// own size to start with), rendered by the viewport itself at that size (screenshot.hpp
// grabViewportAt) and written atomically.
#include <QDialog>
#include <QSize>
#include <QString>

class QSpinBox;

namespace wl::widgets {
class Viewport;
}

namespace wl::gui {

class ViewScreenshotDialog : public QDialog {
  Q_OBJECT
 public:
  ViewScreenshotDialog(QSize initial, QWidget* parent);
  QSize chosenSize() const;

 private:
  QSpinBox* width_;
  QSpinBox* height_;
};

// Asks for the size and then the file (QFileDialog, PNG) and saves the view; a failure
// goes to a message box (screenshotErrorBox) naming the file. Returns the file written
// (empty when cancelled or failed).
QString saveViewScreenshotFromDialog(QWidget* window, widgets::Viewport* viewport);

// Saves viewport's picture at size to file (PNG, atomically); empty, else why not.
QString saveViewScreenshot(widgets::Viewport* viewport, QSize size, const QString& file);

}  // namespace wl::gui
