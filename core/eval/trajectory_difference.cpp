#include "core/eval/trajectory_difference.hpp"

#include <algorithm>
#include <cmath>

namespace wl {

TrajectoryDifference trajectoryDifference(const Trajectory& a, const Trajectory& b) {
  TrajectoryDifference d;
  if (a.empty() || b.empty()) return d;
  double s2 = 0, r2 = 0;
  const double eps = 1e-6;
  for (const auto& p : a) {
    if (p.t < b.front().t - eps || p.t > b.back().t + eps) continue;
    const Pose q = interpolate(b, p.t);
    const double e = (p.pose.translation() - q.translation()).norm();
    const double r = rotationAngleDeg(p.pose.linear().transpose() * q.linear());
    s2 += e * e;
    r2 += r * r;
    d.max_m = std::max(d.max_m, e);
    ++d.common;
  }
  if (d.common) {
    d.rms_m = std::sqrt(s2 / d.common);
    d.rms_deg = std::sqrt(r2 / d.common);
  }
  return d;
}

}  // namespace wl
