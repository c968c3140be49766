#pragma once
// Relative pose error over fixed path distances, KITTI odometry style (Geiger et al.
// 2012, devkit evaluate_odometry.cpp): for every associated start pose i and segment
// length L, j is the first pose whose truth path distance from i is at least L;
//   E = (T_truth_i^-1 T_truth_j)^-1 (T_result_i^-1 T_result_j)
//   translation error = |t(E)| / L (reported in %), rotation error = angle(E) / L (deg/m).
// Relative errors need no alignment. docs/metrics.md has the full definition.
#include <cstddef>
#include <vector>

#include "core/eval/trajectory_error.hpp"

namespace wl {

struct RpeParams {
  std::vector<double> segment_lengths_m = {10.0};
  std::size_t start_step = 1;  // every associated pose starts a segment
};

struct RpeSegmentStats {
  double length_m = 0;
  std::size_t segments = 0;
  double trans_pct = 0;      // mean of 100 |t(E)| / L
  double rot_deg_per_m = 0;  // mean of angle(E) / L
};

struct RelativePoseError {
  std::size_t segments = 0;  // over all lengths
  double trans_pct = 0;      // mean over all segments of every length
  double rot_deg_per_m = 0;
  std::vector<RpeSegmentStats> per_length;
  bool valid() const { return segments > 0; }
};

// path_distance_m[i]: truth path distance of pose i from the first associated pose
// (full-rate truth, see truthPathLength); same size as poses.
RelativePoseError computeRelativePoseError(const AssociatedPoses& poses,
                                           const std::vector<double>& path_distance_m,
                                           const RpeParams& p = {});

// Convenience: distances from the full-rate truth trajectory at the associated times.
std::vector<double> truthPathDistances(const Trajectory& truth, const AssociatedPoses& poses);

}  // namespace wl
