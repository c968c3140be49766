#include "core/eval/relative_pose_error.hpp"

#include <algorithm>
#include <cmath>

namespace wl {
namespace {

// Rotation angle in degrees via the quaternion, accurate near zero (acos of the trace is
// not: its error is about 1e-6 degrees, large against a 10 m segment's rotation drift).
double angleDeg(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w())) * 180.0 / M_PI;
}

}  // namespace

std::vector<double> truthPathDistances(const Trajectory& truth, const AssociatedPoses& poses) {
  std::vector<double> d(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i)
    d[i] = d[i - 1] + truthPathLength(truth, poses.t[i - 1], poses.t[i]);
  return d;
}

RelativePoseError computeRelativePoseError(const AssociatedPoses& a,
                                           const std::vector<double>& dist, const RpeParams& p) {
  RelativePoseError out;
  const std::size_t n = std::min(a.size(), dist.size());
  const std::size_t step = std::max<std::size_t>(1, p.start_step);
  double trans_sum = 0.0, rot_sum = 0.0;
  for (double len : p.segment_lengths_m) {
    if (!(len > 0)) continue;
    RpeSegmentStats s;
    s.length_m = len;
    double ts = 0.0, rs = 0.0;
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; i += step) {
      // Distances are non-decreasing, so the end index only moves forward.
      j = std::max(j, i + 1);
      while (j < n && dist[j] - dist[i] < len) ++j;
      if (j >= n) break;
      const Pose dt = a.truth[i].inverse() * a.truth[j];
      const Pose dr = a.result[i].inverse() * a.result[j];
      const Pose e = dt.inverse() * dr;
      ts += e.translation().norm() / len;
      rs += angleDeg(e.linear()) / len;
      ++s.segments;
    }
    if (s.segments > 0) {
      s.trans_pct = 100.0 * ts / static_cast<double>(s.segments);
      s.rot_deg_per_m = rs / static_cast<double>(s.segments);
      trans_sum += 100.0 * ts;
      rot_sum += rs;
      out.segments += s.segments;
    }
    out.per_length.push_back(s);
  }
  if (out.segments > 0) {
    out.trans_pct = trans_sum / static_cast<double>(out.segments);
    out.rot_deg_per_m = rot_sum / static_cast<double>(out.segments);
  }
  return out;
}

}  // namespace wl
