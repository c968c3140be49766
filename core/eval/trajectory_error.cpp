#include "core/eval/trajectory_error.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace wl {
namespace {

Trajectory sortedByTime(Trajectory t) {
  std::stable_sort(t.begin(), t.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
  return t;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  const double upper = *mid;
  const double lower = *std::max_element(v.begin(), mid);
  return 0.5 * (lower + upper);
}

AteStats statsOf(const std::vector<double>& err, double path_length_m) {
  AteStats s;
  s.poses = err.size();
  if (err.empty()) return s;
  double sq = 0.0, sum = 0.0;
  for (double e : err) {
    sq += e * e;
    sum += e;
    s.max_m = std::max(s.max_m, e);
  }
  s.rmse_m = std::sqrt(sq / static_cast<double>(err.size()));
  s.mean_m = sum / static_cast<double>(err.size());
  s.median_m = median(err);
  s.rmse_pct = path_length_m > 0 ? 100.0 * s.rmse_m / path_length_m : 0.0;
  return s;
}

std::vector<double> positionErrors(const AssociatedPoses& a, const Pose& align) {
  std::vector<double> e(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    e[i] = ((align * a.result[i]).translation() - a.truth[i].translation()).norm();
  return e;
}

}  // namespace

AssociatedPoses associateByTime(const Trajectory& result_in, const Trajectory& truth_in,
                                const TrajectoryErrorParams& p) {
  AssociatedPoses a;
  if (truth_in.empty()) {
    a.unmatched = result_in.size();
    return a;
  }
  const Trajectory truth = sortedByTime(truth_in);
  const Trajectory result = sortedByTime(result_in);
  for (const StampedPose& r : result) {
    if (r.t < truth.front().t - p.time_tolerance_s || r.t > truth.back().t + p.time_tolerance_s) {
      ++a.unmatched;
      continue;
    }
    // The truth samples around r.t; interpolate() clamps at the ends (within tolerance).
    auto hi = std::lower_bound(truth.begin(), truth.end(), r.t,
                               [](const StampedPose& s, double v) { return s.t < v; });
    bool ok = true;
    if (hi != truth.end() && hi != truth.begin() && std::abs(hi->t - r.t) > p.time_tolerance_s) {
      const auto lo = hi - 1;
      ok = std::abs(r.t - lo->t) <= p.time_tolerance_s || hi->t - lo->t <= p.max_truth_gap_s;
    }
    if (!ok) {
      ++a.unmatched;
      continue;
    }
    a.t.push_back(r.t);
    a.result.push_back(r.pose);
    a.truth.push_back(interpolate(truth, r.t));
  }
  return a;
}

Pose firstPoseAlignment(const AssociatedPoses& a) {
  if (a.size() == 0) return Pose::Identity();
  return a.truth.front() * a.result.front().inverse();
}

Pose bestFitAlignment(const AssociatedPoses& a) {
  if (a.size() < 3) return firstPoseAlignment(a);
  Eigen::Matrix3Xd src(3, a.size()), dst(3, a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = a.result[i].translation();
    dst.col(static_cast<Eigen::Index>(i)) = a.truth[i].translation();
  }
  // Umeyama (1991), least-squares rigid transform; degenerate (collinear) sets are
  // still solved, their rotation about the line is arbitrary but the error is correct.
  Pose t = Pose::Identity();
  t.matrix() = Eigen::umeyama(src, dst, false);
  return t;
}

double truthPathLength(const Trajectory& truth_in, double t0, double t1) {
  if (truth_in.empty() || t1 <= t0) return 0.0;
  const Trajectory truth = sortedByTime(truth_in);
  Eigen::Vector3d prev = interpolate(truth, t0).translation();
  double len = 0.0;
  for (const StampedPose& s : truth) {
    if (s.t <= t0 || s.t >= t1) continue;
    len += (s.pose.translation() - prev).norm();
    prev = s.pose.translation();
  }
  len += (interpolate(truth, t1).translation() - prev).norm();
  return len;
}

TrajectoryError computeTrajectoryError(const Trajectory& result, const Trajectory& truth,
                                       const TrajectoryErrorParams& p) {
  TrajectoryError e;
  e.poses = associateByTime(result, truth, p);
  if (e.poses.size() == 0) return e;
  e.truth_path_length_m = truthPathLength(truth, e.poses.t.front(), e.poses.t.back());
  e.alignment = firstPoseAlignment(e.poses);
  e.ate_m = positionErrors(e.poses, e.alignment);
  e.ate = statsOf(e.ate_m, e.truth_path_length_m);
  e.ate_best_fit =
      statsOf(positionErrors(e.poses, bestFitAlignment(e.poses)), e.truth_path_length_m);
  return e;
}

}  // namespace wl
