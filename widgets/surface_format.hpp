#pragma once
// The OpenGL surface format VTK's OpenGL2 backend needs (3.2 core profile, depth and
// stencil, no multisampling: VTK does its own). Call once in main() BEFORE constructing
// the QApplication, so every QOpenGLWidget (each Viewport) gets a compatible context.

namespace wl::widgets {

void setDefaultSurfaceFormat();

}  // namespace wl::widgets
