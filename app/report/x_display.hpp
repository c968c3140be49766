#pragma once
// The X display the report's off-screen views render on. Debian's VTK is built for GLX
// only, and its X render window aborts the process when it cannot open the display
// itself; so the report opens it here (checked for GLX) and hands it to VTK. Opening is
// retried: a loaded Xvfb refuses a share of new connections at random (measured: 39 of
// 300 XOpenDisplay calls in a row failed on the shared 2-core test machine). Kept apart
// from every Qt header (Xlib's macros None, Bool, Status clash with Qt's names).
#include <string>

namespace wl::report {

class XDisplay {
 public:
  XDisplay();  // opens $DISPLAY (a few attempts)
  ~XDisplay();
  XDisplay(const XDisplay&) = delete;
  XDisplay& operator=(const XDisplay&) = delete;

  // The Xlib Display*, for vtkRenderWindow::SetDisplayId; null when none could be opened.
  void* handle() const { return display_; }
  // Why there is no display (empty when there is one).
  const std::string& unavailable() const { return why_; }

 private:
  void* display_ = nullptr;
  std::string why_;
};

}  // namespace wl::report
