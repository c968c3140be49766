#pragma once
// VTK's trackball-camera style (left: rotate, middle or shift+left: pan, right or wheel:
// zoom, ctrl+left: spin) with Waterline's keys: r resets the view to the layers, p picks
// the point under the cursor. VTK's keys that would quit the application (e, q), switch to
// stereo (3) or change representations (w, s) are swallowed.
#include <vtkInteractorStyleTrackballCamera.h>

#include <functional>

namespace wl::widgets {

class ViewportStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static ViewportStyle* New();
  vtkTypeMacro(ViewportStyle, vtkInteractorStyleTrackballCamera)

      std::function<void()> on_reset;         // key r
  std::function<void(int x, int y)> on_pick;  // key p, VTK display coordinates

  void OnChar() override;

 protected:
  ViewportStyle() = default;
};

}  // namespace wl::widgets
