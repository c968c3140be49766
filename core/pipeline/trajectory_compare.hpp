#pragma once
// Comparing trajectories of the same input: the Cauchy-sequence analysis of the seed
// paper's Fig. 5 (how trajectories for different dt differ) and a first-pose-aligned
// ATE against the simulator's truth for `sweep` (core/eval has the full metrics).
#include <cstddef>

#include "core/geometry/pose.hpp"

namespace wl {

struct TrajectoryDifference {
  std::size_t common = 0;  // poses of `a` inside b's time span
  double rms_m = 0, max_m = 0;
  double rms_deg = 0;      // rotation difference, RMS of the angle
};

// Position/rotation difference of a's poses to b interpolated at a's time stamps (both
// in the same map frame: the first used scan's frame, which is the same scan for every
// dt when that scan is accepted).
TrajectoryDifference trajectoryDifference(const Trajectory& a, const Trajectory& b);

struct SimpleAte {
  std::size_t poses = 0;
  double rmse_m = 0;
  double path_length_m = 0;  // of the truth over the result's time span (full rate)
  double rmse_pct = 0;       // 100 * rmse_m / path_length_m
};

// ATE after aligning the first pose: T = truth(t0) * result(t0)^-1 (docs/contract.md metric).
SimpleAte firstPoseAte(const Trajectory& result, const Trajectory& truth);

}  // namespace wl
