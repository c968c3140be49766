#include "widgets/measure_geometry.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace wl::widgets {

double polylineLength(const std::vector<Eigen::Vector3d>& points) {
  double sum = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) sum += (points[i] - points[i - 1]).norm();
  return sum;
}

std::optional<PickHit> pickNearestOnScreen(const std::vector<PickSource>& sources,
                                           const PickCamera& camera, double x_px, double y_px,
                                           double radius_px) {
  const double r2 = radius_px * radius_px;
  const double half_w = 0.5 * camera.width_px, half_h = 0.5 * camera.height_px;
  std::vector<PickHit> candidates;
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const PickSource& src = sources[s];
    if (!src.xyz) continue;
    const Eigen::Matrix4d clip = camera.clip_from_world * src.world_from_local;
    for (std::size_t i = 0; i < src.count; ++i) {
      const float* p = src.xyz + 3 * i;
      const double px = p[0], py = p[1], pz = p[2];
      const double cw = clip(3, 0) * px + clip(3, 1) * py + clip(3, 2) * pz + clip(3, 3);
      if (!(cw > 0.0)) continue;  // behind the eye (or NaN)
      const double cx = clip(0, 0) * px + clip(0, 1) * py + clip(0, 2) * pz + clip(0, 3);
      const double cy = clip(1, 0) * px + clip(1, 1) * py + clip(1, 2) * pz + clip(1, 3);
      // The offset from the click in pixels times cw (y down, as Qt counts): no division
      // for the points beyond the radius, nearly all of them.
      const double ex = (cx + cw) * half_w - x_px * cw;
      const double ey = (cw - cy) * half_h - y_px * cw;
      if (ex * ex + ey * ey > r2 * cw * cw) continue;
      const double d2 = (ex * ex + ey * ey) / (cw * cw);
      const double cz = clip(2, 0) * px + clip(2, 1) * py + clip(2, 2) * pz + clip(2, 3);
      if (cz < -cw || cz > cw) continue;  // outside the near / far planes: not drawn
      PickHit hit;
      hit.source = s;
      hit.index = i;
      hit.world = (src.world_from_local * Eigen::Vector4d(px, py, pz, 1.0)).head<3>();
      hit.screen_distance_px = std::sqrt(d2);
      hit.depth_m = -(camera.view_from_world * hit.world.homogeneous()).z();
      candidates.push_back(hit);
    }
  }
  if (candidates.empty()) return std::nullopt;
  double front = std::numeric_limits<double>::infinity();
  for (const PickHit& c : candidates) front = std::min(front, c.depth_m);
  const double pixel_m =
      camera.pixel_size_base + camera.pixel_size_per_depth * std::max(front, 0.0);
  const double slab = 2.0 * radius_px * pixel_m;
  std::size_t best = 0;  // the front-most candidate is always within the slab
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (candidates[i].depth_m == front) best = i;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const PickHit& c = candidates[i];
    if (c.depth_m > front + slab) continue;  // hidden behind the surface at the click
    const PickHit& b = candidates[best];
    if (c.screen_distance_px < b.screen_distance_px ||
        (c.screen_distance_px == b.screen_distance_px && c.depth_m < b.depth_m))
      best = i;
  }
  return candidates[best];
}

}  // namespace wl::widgets
