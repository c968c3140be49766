#pragma once
// How two trajectories of the same input differ: the Cauchy-sequence analysis of the seed
// paper's Fig. 5 (how the trajectories for different dt differ), used by `sweep`. The
// error against the truth is computeTrajectoryError (trajectory_error.hpp).
#include <cstddef>

#include "core/geometry/pose.hpp"

namespace wl {

struct TrajectoryDifference {
  std::size_t common = 0;  // poses of `a` inside b's time span
  double rms_m = 0, max_m = 0;
  double rms_deg = 0;  // rotation difference, RMS of the angle
};

// Position/rotation difference of a's poses to b interpolated at a's time stamps (both
// in the same map frame: the first used scan's frame, which is the same scan for every
// dt when that scan is accepted).
TrajectoryDifference trajectoryDifference(const Trajectory& a, const Trajectory& b);

}  // namespace wl
