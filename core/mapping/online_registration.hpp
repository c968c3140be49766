#pragma once
// Algorithm 1 of the seed paper, one scan at a time:
//   P' = SpatialSubSampling(P[i], s); T = ICP(MergedData, P', T0); MergedData += T P'.
// Differences from the paper, each documented in docs/pipeline.md:
//  - the merged map is kept in the first used scan's frame (the map frame of CONTRACT.md)
//    and the scan is registered into it; the paper transforms the map into each new
//    scan's frame instead, which is the same registration with the inverse bookkeeping;
//  - T0 is the last good pose advanced by the last motion (constant velocity) instead
//    of the identity: the residual motion ICP must find is the vehicle's acceleration
//    over dt, not its speed, so the same bound converges more often and faster;
//  - correspondences are bounded by max_speed * dt + margin (Sec. 4.2); with the
//    constant-velocity guess the guess's error is bounded by the change of speed,
//    max_accel * dt^2, which is used when smaller. This wide first pass runs on the scan
//    re-sampled at coarse_cell_m (few points: the wide search is affordable), then a
//    second pass on the whole sub-sampled scan with the tight fine_correspondence_m;
//  - a pass that reaches the iteration cap is kept (the cap is the paper's time bound);
//    a registration fails ("not_converged") when ICP stopped for lack of
//    correspondences or a degenerate step;
//  - the registration target is a bounded voxel map (VoxelMap + removeFarFrom), so the
//    cost of a scan does not grow with the mission;
//  - sky-looking scans and failed registrations are rejected with a reason; the next
//    scan is registered from the last good pose.
#include <optional>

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
    p.max_iterations = 30;
    p.metric = IcpMetric::PointToPlane;  // planar decks and walls: point-to-point slides
    p.kernel = RobustKernel::Huber;
    p.convergence_translation_m = 5e-4;
    p.convergence_rotation_deg = 5e-3;
    return p;
  }
  double max_speed_mps = 3.0;          // bound = max_speed_mps * (t - t_last) + margin
  double max_accel_mps2 = 1.5;         // with constant velocity: bound <= max_accel * gap^2 + margin
  double coarse_cell_m = 0.0;          // first pass on the scan re-sampled at this cell (0: off)
  double correspondence_margin_m = 0.3;
  double fine_correspondence_m = 0.5;  // 0: single pass
  bool constant_velocity = true;
  double min_range_m = 0.5, max_range_m = 120.0;
  std::size_t min_points_per_scan = 1000;
  double min_goodness = 0.3;
  double max_jump_m = 2.0, max_rotation_deg = 20.0;
  double map_voxel_m = 1.0;
  int map_points_per_voxel = 20;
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

  RegistrationParams p_;
  VoxelMap target_;
  MapAccumulator merged_;
  Trajectory trajectory_;
  std::vector<std::size_t> used_;
};

}  // namespace wl
