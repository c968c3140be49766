#pragma once
// Translates Qt input events into VTK interactor events (the job VTK's own, Qt5-only,
// QVTKInteractorAdapter does). Positions are converted from logical widget pixels to
// VTK's device pixels with y pointing up.
class QEvent;
class vtkRenderWindowInteractor;

namespace wl::widgets {

// Returns true when the event was one the interactor takes (mouse, wheel, key,
// enter/leave). device_pixel_ratio scales positions; height_px is the render height.
bool forwardToInteractor(vtkRenderWindowInteractor* interactor, QEvent* event,
                         double device_pixel_ratio, int height_px);

}  // namespace wl::widgets
