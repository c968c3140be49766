#include "widgets/viewport_style.hpp"

#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

namespace wl::widgets {

vtkStandardNewMacro(ViewportStyle);

void ViewportStyle::OnChar() {
  vtkRenderWindowInteractor* rwi = this->Interactor;
  if (!rwi) return;
  switch (rwi->GetKeyCode()) {
    case 'r':
    case 'R':
      if (on_reset) on_reset();
      rwi->Render();
      return;
    case 'p':
    case 'P': {
      const int* pos = rwi->GetEventPosition();
      if (on_pick) on_pick(pos[0], pos[1]);
      return;
    }
    case 'e':
    case 'E':
    case 'q':
    case 'Q':
    case '3':
    case 'w':
    case 'W':
    case 's':
    case 'S':
    case 'j':
    case 'J':
    case 't':
    case 'T':
    case 'u':
    case 'U':
      return;
    default:
      vtkInteractorStyleTrackballCamera::OnChar();
  }
}

}  // namespace wl::widgets
