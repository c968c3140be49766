#pragma once
// The window's view state as the project file stores it (core/project/project_file.hpp
// ProjectView, CameraState): the display settings by name (colouring "height", colour map
// "cool_warm"), and the viewport's camera.
#include <optional>

#include "app/gui/view_parameters.hpp"
#include "core/project/project_file.hpp"

namespace wl::widgets {
class Viewport;
}

namespace wl::gui {

ViewParameters viewFromProject(const ProjectView& v);
// camera: the viewport's, when one is to be stored.
ProjectView projectViewOf(const ViewParameters& v, const std::optional<CameraState>& camera);

// The viewport renderer's active camera.
CameraState cameraOf(const widgets::Viewport& viewport);
// Puts the camera there (clipping range reset to what is drawn) and repaints.
void applyCamera(widgets::Viewport& viewport, const CameraState& camera);

}  // namespace wl::gui
