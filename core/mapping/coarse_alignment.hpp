#pragma once
// Step 3 of each registration: point-to-plane ICP of the scan re-sampled at the coarse
// cell against the coarse map, with the correspondence bound halved from a wide one down
// to the fine stage's (annealing: the wide bound captures the large rotations of a
// rolling kayak, the halving stops wrong far matches from biasing the result), and a
// Gaussian prior on the predicted position: a jetty's deck and walls leave the along-
// jetty direction to the pillar rows, whose 4 m period otherwise aliases.
#include "core/geometry/point_cloud.hpp"
#include "core/mapping/motion_prediction.hpp"
#include "core/mapping/registration_params.hpp"
#include "core/registration/icp.hpp"

namespace wl {

struct CoarseResult {
  Pose pose = Pose::Identity();  // the start of the fine stage
  int iterations = 0;
  bool lost = false;  // an annealing step failed: pose is the last good guess
};

// fine_bound_m: where the annealing ends (at least twice the coarse map cell).
CoarseResult coarseAlignment(const IcpCloudTarget& target, const PointCloud& coarse_scan,
                             const Pose& start, const MotionPrediction& prediction,
                             const CoarseParams& p, const IcpParams& fine_icp, double fine_bound_m);

}  // namespace wl
