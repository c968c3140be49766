#pragma once
// Algorithm 1 of the seed paper, one scan at a time:
//   P' = SpatialSubSampling(P[i], s); T = ICP(MergedData, P', T0); MergedData += T P'.
// Differences from the paper, each documented in docs/pipeline.md:
//  - the merged map is kept in the first used scan's frame (the map frame of CONTRACT.md)
//    and the scan is registered into it; the paper transforms the map into each new
//    scan's frame instead, which is the same registration with the inverse bookkeeping;
//  - T0 is the last good pose with its position advanced by the last motion (constant
//    velocity, over a span comparable to the gap: registerSequence registers every scan
//    for bootstrap_s after the first, so the first dt step already has a velocity) and
//    its rotation kept (waves reverse the roll within seconds, so
//    extrapolating it is worse; predict_rotation switches that on);
//  - waves roll/pitch the kayak by up to ~20 deg between scans 1 s apart, beyond a local
//    ICP's basin. So each scan goes through three steps (docs/registration.md):
//    1. attitude search: a coarse-to-fine grid over rotation offsets about the sensor
//       axes from both rotation hypotheses, scored by the truncated distance of the
//       scan re-sampled at coarse_cell_m to the coarse map (one point per
//       coarse_map_cell_m cell, k-d tree);
//    2. coarse stage: point-to-plane ICP (damped, point rows where no plane, a prior on
//       the predicted position so the 4 m pillar period cannot alias) against the coarse
//       map with the bound halved from max(coarse_correspondence_m, speed bound);
//    3. fine stage: the configured ICP (Eq. (1) or point-to-plane) of the whole
//       sub-sampled scan against the voxel map with fine_correspondence_m, then again
//       from its result shifted by +-fine_hypothesis_m along the direction of travel,
//       keeping the result with the most scan points within the overlap distance (a
//       jetty's beams and pillars give the fine stage false minima ~0.36 m along the
//       track, with twice the residual, and the coarse stage's start is often 0.3 m off);
//  - a pass that reaches the iteration cap is kept (the cap is the paper's time bound);
//    a registration fails ("not_converged") when ICP stopped for lack of
//    correspondences or a degenerate step;
//  - the registration target is a bounded voxel map (VoxelMap + removeFarFrom), so the
//    cost of a scan does not grow with the mission;
//  - sky-looking scans and failed registrations are rejected with a reason; the next
//    scan is registered from the last good pose. A registration whose residual jumps
//    to max_residual_ratio x the recent median is rejected as high_residual (a small
//    view of a boat's hull locked 20 deg off with 0.23 m against the usual 0.05-0.1 m),
//    at most 5 times in a row (0.5 s at 10 Hz): then the view itself has changed.
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/mapping/map_accumulator.hpp"
#include "core/mapping/scan_record.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_map.hpp"

namespace wl {

struct RegistrationParams {
  double cell_size_m = 0.18;           // s
  double dt_s = 1.0;                   // Δt (used by registerSequence for scan selection)
  IcpParams icp = defaultIcp();        // max_correspondence_m is set per scan
  static IcpParams defaultIcp() {
    IcpParams p;
    p.max_iterations = 60;
    p.metric = IcpMetric::PointToPlane;  // planar decks and walls: point-to-point slides
    p.kernel = RobustKernel::Huber;
    p.convergence_translation_m = 5e-4;
    p.convergence_rotation_deg = 5e-3;
    return p;
  }
  double max_speed_mps = 3.0;          // bound = max_speed_mps * (t - t_last) + margin
  double max_accel_mps2 = 1.5;         // with constant velocity: bound <= max_accel * gap^2 + margin
  double coarse_cell_m = 1.0;          // coarse stage: scan re-sampled at this cell (0: off)
  double coarse_map_cell_m = 0.5;      // coarse stage target: the map at this cell
  double coarse_correspondence_m = 4.0;  // coarse stage starts at max(this, speed bound)
  int coarse_iterations = 10;          // per annealing step
  IcpMetric coarse_metric = IcpMetric::PointToPlane;  // wide basin, fast on large rotations
  double coarse_prior_sigma_m = 0.5;   // coarse stage: prior on the predicted position (0: off)
  double attitude_search_deg = 15.0;   // coarse stage first scores roll/pitch offsets up to this
  double attitude_search_yaw_deg = 15.0;  // and yaw offsets up to this (turns at the ends)
  double attitude_search_step_deg = 5.0;
  double attitude_search_radius_m = 1.0;  // truncation of the score's distances
  double bootstrap_s = 1.0;            // registerSequence: every scan for this long after the first
  bool predict_rotation = false;       // constant velocity also extrapolates the rotation
  double correspondence_margin_m = 0.3;
  double fine_correspondence_m = 0.5;  // 0: single pass
  double fine_hypothesis_m = 0.4;      // fine stage also from +-this along the travel (0: off)
  bool constant_velocity = true;
  double min_range_m = 0.5, max_range_m = 120.0;
  std::size_t min_points_per_scan = 1000;
  double min_goodness = 0.3;
  // A registration whose fine residual exceeds this many times the median of the last 5
  // used scans' is rejected (high_residual), at most 5 times in a row (0: off).
  double max_residual_ratio = 2.5;
  double max_jump_m = 4.0, max_rotation_deg = 60.0;  // a turning kayak in a wake: 35 deg/s + 20 deg roll
  double map_voxel_m = 0.5;
  int map_points_per_voxel = 30;
  double map_radius_m = 100.0;
};

// A scan after range crop and sub-sampling (computed off the registration thread).
struct PreparedScan {
  std::size_t index = 0;
  double t = 0;
  std::size_t points_raw = 0, points_used = 0;
  PointCloud sampled;  // at cell_size_m: the second ICP pass and the map
  PointCloud coarse;   // at coarse_cell_m: the first ICP pass (empty: use sampled)
};
// Range crop [min_range_m, max_range_m] of the finite points, then voxelDownsample at s
// (and at coarse_cell_m when that is coarser).
PreparedScan prepareScan(const PointCloud& raw, std::size_t index, const RegistrationParams& p);

class OnlineRegistration {
 public:
  explicit OnlineRegistration(RegistrationParams p);
  ~OnlineRegistration();

  // Registers one prepared scan; returns its record. Used scans extend trajectory() and
  // the maps; rejected ones change nothing.
  ScanRecord add(const PreparedScan& scan);
  ScanRecord add(const PointCloud& raw, std::size_t index = 0);

  const Trajectory& trajectory() const { return trajectory_; }
  const std::vector<std::size_t>& usedIndices() const { return used_; }
  const VoxelMap& target() const { return target_; }
  // The merged sub-sampled map in the map frame (map.ply).
  PointCloud mergedMap() const { return merged_.cloud(); }
  const RegistrationParams& params() const { return p_; }

 private:
  Pose predict(double t) const;
  // predict(t) and, with constant velocity, the same position with the other rotation
  // hypothesis (last rotation kept / extrapolated).
  std::vector<Pose> predictions(double t) const;
  // The last pose advanced by the last motion over t (capped at 3 intervals); none
  // without constant_velocity or two poses.
  std::optional<Pose> constantVelocity(double t) const;

  RegistrationParams p_;
  VoxelMap target_;
  VoxelMap coarse_map_;                            // one point per coarse cell
  std::unique_ptr<IcpCloudTarget> coarse_target_;  // k-d tree over coarse_map_
  MapAccumulator merged_;
  Trajectory trajectory_;
  std::vector<std::size_t> used_;
  std::vector<double> used_residuals_m_;  // fine-stage residual of each registered used scan
  int residual_rejections_ = 0;           // consecutive high_residual rejections
};

}  // namespace wl
