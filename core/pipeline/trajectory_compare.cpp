#include "core/pipeline/trajectory_compare.hpp"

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

SimpleAte firstPoseAte(const Trajectory& result, const Trajectory& truth) {
  SimpleAte a;
  if (result.empty() || truth.empty()) return a;
  const Pose align = interpolate(truth, result.front().t) * result.front().pose.inverse();
  double s2 = 0;
  for (const auto& p : result) {
    if (p.t < truth.front().t - 1e-6 || p.t > truth.back().t + 1e-6) continue;
    const Eigen::Vector3d e = (align * p.pose).translation() - interpolate(truth, p.t).translation();
    s2 += e.squaredNorm();
    ++a.poses;
  }
  if (a.poses) a.rmse_m = std::sqrt(s2 / a.poses);
  // Truth path over the result's span, on every truth sample (not the result's rate).
  const double t0 = result.front().t, t1 = result.back().t;
  Eigen::Vector3d last = interpolate(truth, t0).translation();
  for (const auto& q : truth) {
    if (q.t <= t0 || q.t >= t1) continue;
    a.path_length_m += (q.pose.translation() - last).norm();
    last = q.pose.translation();
  }
  a.path_length_m += (interpolate(truth, t1).translation() - last).norm();
  if (a.path_length_m > 0) a.rmse_pct = 100.0 * a.rmse_m / a.path_length_m;
  return a;
}

}  // namespace wl
