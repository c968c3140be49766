#pragma once
// One scan's points in the map frame, as Algorithm 2 (seed paper, lines 6-7) places them
// in the dense cloud. The one definition used by dense.ply's writer (StreamingPlyWriter)
// and by the stages that regenerate the dense cloud scan by scan (DenseScanStream), so
// both hold the same points, bit for bit, in the same order.
#include <Eigen/Core>
#include <cstddef>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"

namespace wl {

// Calls fn(i, m) for every point i of scan, in order, that is finite and within
// max_range_m of the sensor (0: no limit), with m its position in the map frame:
// R * q + t in float, R and t the pose's rotation and translation rounded to float.
// Returns the number of points passed to fn.
template <class Fn>
std::size_t projectScan(const PointCloud& scan, const Pose& pose, double max_range_m, Fn&& fn) {
  const Eigen::Matrix3f R = pose.linear().cast<float>();
  const Eigen::Vector3f b = pose.translation().cast<float>();
  const float r2max = max_range_m > 0 ? static_cast<float>(max_range_m * max_range_m) : 0.0f;
  std::size_t n = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3f& q = scan.points[i];
    if (!q.allFinite()) continue;
    if (r2max > 0 && q.squaredNorm() > r2max) continue;
    const Eigen::Vector3f m = R * q + b;
    fn(i, m);
    ++n;
  }
  return n;
}

}  // namespace wl
