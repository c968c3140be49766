#include "app/report/x_display.hpp"

#include <GL/glx.h>
#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace wl::report {

XDisplay::XDisplay() {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) {
    why_ = "no X display: DISPLAY is not set";
    return;
  }
  constexpr int kAttempts = 20;
  ::Display* dpy = nullptr;
  for (int i = 0; i < kAttempts && !dpy; ++i) {
    if (i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    dpy = XOpenDisplay(nullptr);
  }
  if (!dpy) {
    why_ = std::string("cannot open the X display ") + name;
    return;
  }
  int error_base = 0, event_base = 0;
  if (!glXQueryExtension(dpy, &error_base, &event_base)) {
    XCloseDisplay(dpy);
    why_ = std::string("the X display ") + name + " has no GLX extension";
    return;
  }
  display_ = dpy;
}

XDisplay::~XDisplay() {
  if (display_) XCloseDisplay(static_cast<::Display*>(display_));
}

}  // namespace wl::report
