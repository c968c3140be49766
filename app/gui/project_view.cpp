#include "app/gui/project_view.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <string>

#include "widgets/viewport.hpp"

namespace wl::gui {
namespace {

using widgets::CloudColouring;
using widgets::ColourMap;

// The project file's names, in the order of the enums (widgets/cloud_layer.hpp,
// widgets/colour_map.hpp) and of projectColourings() / projectColourMaps().
constexpr std::array<CloudColouring, 4> kColourings = {
    CloudColouring::Height, CloudColouring::Intensity, CloudColouring::Uniform,
    CloudColouring::Source};
constexpr std::array<ColourMap, 4> kColourMaps = {ColourMap::Viridis, ColourMap::Inferno,
                                                  ColourMap::CoolWarm, ColourMap::Grey};

template <typename E, std::size_t N>
E fromName(const std::string& name, const std::vector<std::string>& names,
           const std::array<E, N>& values) {
  const auto it = std::find(names.begin(), names.end(), name);
  const auto i = static_cast<std::size_t>(it - names.begin());
  return i < N ? values[i] : values[0];
}

template <typename E, std::size_t N>
std::string nameOf(E value, const std::vector<std::string>& names, const std::array<E, N>& values) {
  const auto it = std::find(values.begin(), values.end(), value);
  return names.at(static_cast<std::size_t>(it - values.begin()) % N);
}

}  // namespace

ViewParameters viewFromProject(const ProjectView& v) {
  ViewParameters out;
  out.current_scan = v.current_scan;
  out.colouring = fromName(v.colouring, projectColourings(), kColourings);
  out.colour_map = fromName(v.colour_map, projectColourMaps(), kColourMaps);
  out.point_size_px = v.point_size_px;
  out.accumulate = v.accumulate;
  return out;
}

ProjectView projectViewOf(const ViewParameters& v, const std::optional<CameraState>& camera) {
  ProjectView out;
  out.current_scan = v.current_scan;
  out.colouring = nameOf(v.colouring, projectColourings(), kColourings);
  out.colour_map = nameOf(v.colour_map, projectColourMaps(), kColourMaps);
  out.point_size_px = v.point_size_px;
  out.accumulate = v.accumulate;
  out.camera = camera;
  return out;
}

CameraState cameraOf(const widgets::Viewport& viewport) {
  vtkCamera* c = viewport.renderer()->GetActiveCamera();
  CameraState s;
  c->GetPosition(s.position.data());
  c->GetFocalPoint(s.focal_point.data());
  c->GetViewUp(s.view_up.data());
  s.view_angle_deg = c->GetViewAngle();
  return s;
}

void applyCamera(widgets::Viewport& viewport, const CameraState& s) {
  vtkCamera* c = viewport.renderer()->GetActiveCamera();
  c->SetPosition(s.position.data());
  c->SetFocalPoint(s.focal_point.data());
  c->SetViewUp(s.view_up.data());
  c->SetViewAngle(s.view_angle_deg);
  viewport.renderer()->ResetCameraClippingRange();
  viewport.update();
}

}  // namespace wl::gui
