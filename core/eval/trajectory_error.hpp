#pragma once
// Trajectory accuracy of a reconstruction against the simulator's truth (docs/metrics.md):
// association by timestamp, first-pose alignment, absolute trajectory error (ATE) and a
// best-fit (Umeyama SE3) ATE reported separately.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/geometry/pose.hpp"

namespace wl {

struct TrajectoryErrorParams {
  // A result pose is associated with the truth interpolated at its time stamp when the
  // time stamp lies inside the truth's time span (widened by this tolerance) and the two
  // truth samples around it are at most max_truth_gap_s apart.
  double time_tolerance_s = 1e-3;
  double max_truth_gap_s = 0.5;
};

// Result and truth poses at the same time stamps, result in its own map frame.
struct AssociatedPoses {
  std::vector<double> t;
  std::vector<Pose> result;
  std::vector<Pose> truth;
  std::size_t unmatched = 0;  // result poses without a truth pose (outside span or gap)
  std::size_t size() const { return t.size(); }
};

AssociatedPoses associateByTime(const Trajectory& result, const Trajectory& truth,
                                const TrajectoryErrorParams& p = {});

// T_align = T_truth(t0) * T_result(t0)^-1 with t0 the first associated pose: maps the
// result's map frame (the first used scan's sensor frame) into the truth frame.
Pose firstPoseAlignment(const AssociatedPoses& a);

// Best-fit rigid alignment (Umeyama 1991, no scale) of result positions onto truth
// positions.
Pose bestFitAlignment(const AssociatedPoses& a);

struct AteStats {
  std::size_t poses = 0;
  double rmse_m = 0, mean_m = 0, median_m = 0, max_m = 0;
  double rmse_pct = 0;  // 100 * rmse_m / truth path length over the associated span
};

struct TrajectoryError {
  AssociatedPoses poses;
  Pose alignment = Pose::Identity();  // first-pose alignment (result map -> truth)
  std::vector<double> ate_m;          // per associated pose, first-pose aligned
  AteStats ate;                       // first-pose aligned (the CONTRACT figure)
  AteStats ate_best_fit;              // Umeyama aligned, for reference
  double truth_path_length_m = 0;     // full-rate truth path over [t_first, t_last]
};

// Truth path length between t0 and t1 measured on every truth sample in between (plus
// the interpolated end points), so it does not depend on the result's pose rate.
double truthPathLength(const Trajectory& truth, double t0, double t1);

// When no pose can be associated, poses is empty and every figure 0 (callers report it).
TrajectoryError computeTrajectoryError(const Trajectory& result, const Trajectory& truth,
                                       const TrajectoryErrorParams& p = {});

}  // namespace wl
