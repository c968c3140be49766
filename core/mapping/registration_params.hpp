#pragma once
// The parameters of Algorithm 1 (online registration), grouped by the step that reads
// them, in the order OnlineRegistration::add and registerSequence run those steps
// (docs/registration.md). Every field is a row of the pipeline's parameter table
// (core/pipeline/parameter_table.cpp), where its help text, range and unit live.
#include <cstddef>

#include "core/registration/attitude_search.hpp"
#include "core/registration/icp.hpp"

namespace wl {

// Range crop and sub-sampling of each scan (Algorithm 1 line 3).
struct ScanFilterParams {
  // The table's min_range_m and max_scan_range_m (max_range_m is occupancy's ray limit).
  double min_range_m = 0.5, max_scan_range_m = 120.0;
  std::size_t min_points_per_scan = 1000;  // fewer returns: a sky-looking scan (Sec. 6)
};

// Prediction of the pose at the scan's time and the correspondence bound (Sec. 4.2).
struct PredictionParams {
  bool constant_velocity = true;  // last pose + last motion (else the last pose)
  bool predict_rotation = false;  // also extrapolate the rotation (rolling seas: worse)
  bool predict_heave =
      true;  // also extrapolate the motion along the map's z (docs/registration.md)
  double max_speed_mps = 3.0;            // motion bound: max_speed_mps * gap ...
  double max_accel_mps2 = 1.5;           // ... or, with a velocity, max_accel_mps2 * gap^2
  double correspondence_margin_m = 0.3;  // added to the motion bound (noise, lever arms)
  // With predict_heave, the height is extrapolated from the motion over at least this
  // span, and kept until the poses span that long (the rest of the motion: over half the
  // gap). 0: half the gap, like the rest (docs/registration.md, "Prediction": no value
  // helped over 20 seeds).
  double heave_span_s = 0.0;
};

// Coarse alignment against the coarse map (one point per coarse_map_cell_m cell).
struct CoarseParams {
  double cell_m = 1.0;            // the scan re-sampled at this cell (0: no coarse stage)
  double map_cell_m = 0.5;        // target: the merged map at this cell
  double correspondence_m = 4.0;  // the annealed bound starts at max(this, motion bound)
  int iterations = 10;            // per annealing step
  IcpMetric metric = IcpMetric::PointToPlane;
  double prior_sigma_m = 0.5;  // prior on the predicted position (0: off)
};

// Fine alignment of the whole sub-sampled scan against the voxel map.
struct FineParams {
  IcpParams icp = defaultIcp();   // max_correspondence_m is set per scan
  double correspondence_m = 0.5;  // bound of the fine stage (0: the motion bound)
  double hypothesis_m = 0.4;      // also from +-this along the travel (0: off)
  // Prior on the predicted position, as a share of the strongest translational constraint
  // (IcpParams::prior_share; 0: off).
  double prior_share = 0;
  static IcpParams defaultIcp() {
    IcpParams p;
    p.max_iterations = 60;
    p.metric = IcpMetric::PlaneToPlane;  // docs/registration.md: the most accurate on small views
    p.kernel = RobustKernel::Huber;
    p.point_fallback = true;  // the parameter table's icp_point_fallback
    p.convergence_translation_m = 5e-4;
    p.convergence_rotation_deg = 5e-3;
    return p;
  }
};

// Which registrations are kept (rejection_policy.hpp).
struct RejectionParams {
  double min_goodness = 0.3;
  // Less of the scan within the overlap distance of the map than this share of the recent
  // registrations' median: a lock on the wrong place, or a structure that changed.
  double min_overlap_share = 0.4;
  // Fine residual above this many times the median of the last used scans' is rejected
  // as high_residual (0: off).
  double max_residual_ratio = 2.5;
  double max_jump_m = 4.0, max_rotation_deg = 60.0;  // beyond: implausible_jump
  // A registration that moves farther from the prediction than the motion bound is kept
  // only when its fit is clearly better than the best fit within the bound: at least this
  // much more of the scan on the map (overlap share); else beyond_motion_bound.
  double beyond_bound_overlap_gain = 0.05;
};

// The merged map, the registration target (Algorithm 1 lines 6-7).
struct MapParams {
  double voxel_m = 0.5;
  int points_per_voxel = 30;
  double radius_m = 100.0;  // voxels farther from the vehicle are dropped
};

// Which scans registerSequence registers (Algorithm 1 line 2 plus tracking).
struct TrackingParams {
  double bootstrap_s = 1.0;  // every scan for this long after the first used one
  // Tracking scans between the dt grid's scans: the gap to the last registered pose is cut
  // so that the predicted rotation stays within this share of the attitude search's yaw
  // range and the unpredictable translation (max_accel * gap^2) within the coarse stage's
  // reach, and halved after a failed or doubtful registration (down to the scan period).
  bool adaptive = true;
  double rotation_budget_share = 0.5;
  // Below this share of the mission tracked, the run reports failure (CLI exit 4).
  double min_tracked_pct = 90.0;
};

// Global relocalisation after consecutive failures, and new segments when it fails.
struct RecoveryParams {
  int failures_before_relocalise = 5;  // consecutive failed scans at the sensor's rate
  double relocalise_every_s = 0.5;     // then one attempt per this interval
  double segment_after_s = 3.0;        // without success for this long: a new segment
  double rejoin_every_s = 1.0;         // a segment tries to join the map this often
  double feature_cell_m = 0.4;         // FPFH: the scan and the map at this cell
  double normal_radius_m = 1.0;
  double feature_radius_m = 2.0;
  double search_radius_m = 60.0;  // map points within this of the last pose
};

struct RegistrationParams {
  double cell_size_m = 0.18;  // s, the spatial resolution (Sec. 4.2)
  double dt_s = 1.0;          // the temporal resolution: the map's sampling period
  ScanFilterParams scan;
  PredictionParams prediction;
  AttitudeSearchParams attitude;
  CoarseParams coarse;
  FineParams fine;
  RejectionParams rejection;
  MapParams map;
  TrackingParams tracking;
  RecoveryParams recovery;
};

}  // namespace wl
