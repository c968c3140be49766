#pragma once
// Step 4 of each registration: the configured ICP (Eq. (1), point-to-plane or
// plane-to-plane) of the whole sub-sampled scan against the voxel map (plane-to-plane with
// a point-to-plane second opinion over long gaps), then again from its result shifted by
// +-hypothesis_m along the direction of travel. The direction of travel is the one a
// structure of transverse beams and pillar rows constrains least and the motion model
// predicts worst (surge in waves); on the jetty the fine stage's basin there is only
// ~0.2 m wide and a false minimum lies ~0.36 m along the track with twice the residual.
#include "core/geometry/point_cloud.hpp"
#include "core/mapping/motion_prediction.hpp"
#include "core/mapping/registration_params.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_map.hpp"

namespace wl {

struct FineResult {
  IcpResult icp;
  int iterations = 0;           // every pass together (first, screens, refinements)
  bool failed = false;          // ICP stopped for lack of matches or a degenerate step
  int hypothesis = 0;           // -1 / +1: an along-track hypothesis replaced the first result
  bool second_opinion = false;  // point-to-plane replaced the plane-to-plane result
  double bound_m = 0;           // the correspondence bound used
};

// The fine bound: min(fine correspondence_m, the prediction's correspondence bound).
double fineBound(const MotionPrediction& prediction, const FineParams& p);

FineResult fineAlignment(const VoxelMap& target, const PointCloud& scan, const Pose& start,
                         const MotionPrediction& prediction, const FineParams& p);

}  // namespace wl
