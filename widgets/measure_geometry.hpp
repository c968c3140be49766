#pragma once
// The geometry behind the Measure tool (app/gui/measurements): lengths of picked point
// chains, and picking the shown point nearest to a click.
//
// Picking works on the points themselves, not on a ray intersection: every shown point is
// projected to the screen with the camera's world-to-clip transform (one pass, no index
// to build or keep up to date when a layer changes), the points within radius_px of the
// click are the candidates, the nearest of them to the camera is the surface the user
// sees there, and of the candidates at that surface (depth within a slab of two pick
// radii, in metres at that depth) the one nearest to the click on the screen wins. The
// picked point is a stored point, exact to its float coordinates.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace wl::widgets {

// Sum of the segment lengths of the chain p0, p1, ... (0 for fewer than two points).
double polylineLength(const std::vector<Eigen::Vector3d>& points);

// One set of shown points (a layer's vertices) with its model-to-world transform.
struct PickSource {
  const float* xyz = nullptr;  // count x 3 floats, the layer's own frame
  std::size_t count = 0;
  Eigen::Matrix4d world_from_local = Eigen::Matrix4d::Identity();
};

// The camera as the renderer has it, in device pixels.
struct PickCamera {
  Eigen::Matrix4d clip_from_world = Eigen::Matrix4d::Identity();  // projection * view
  Eigen::Matrix4d view_from_world = Eigen::Matrix4d::Identity();  // eye looks along -z
  int width_px = 1, height_px = 1;
  // Metres one pixel spans at depth d: pixel_size_base + pixel_size_per_depth * d (parallel
  // projection: base only; perspective: 2 tan(view angle / 2) / height per metre of depth).
  double pixel_size_base = 0.0;
  double pixel_size_per_depth = 0.0;
};

struct PickHit {
  std::size_t source = 0;  // index into the sources
  std::size_t index = 0;   // point index within the source
  Eigen::Vector3d world = Eigen::Vector3d::Zero();
  double screen_distance_px = 0.0;
  double depth_m = 0.0;  // along the view direction
};

// The shown point nearest to the click at (x_px, y_px) (device pixels, origin at the top
// left, y down) within radius_px; nullopt when no point lies within it.
std::optional<PickHit> pickNearestOnScreen(const std::vector<PickSource>& sources,
                                           const PickCamera& camera, double x_px, double y_px,
                                           double radius_px);

}  // namespace wl::widgets
