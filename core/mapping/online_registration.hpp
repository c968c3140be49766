#pragma once
// Algorithm 1 of the seed paper, one scan at a time:
//   P' = SpatialSubSampling(P[i], s); T = ICP(MergedData, P', T0); MergedData += T P'.
// add() runs it as named steps (docs/registration.md "Registering a sequence"):
//   1. predictMotion: T0 and the motion bound (motion_prediction.hpp);
//   2. attitudeSearch: the rotation offsets a rolling, turning kayak needs
//      (core/registration/attitude_search.hpp);
//   3. coarseAlignment against the coarse map (coarse_alignment.hpp);
//   4. fineAlignment against the voxel map, with its along-track hypotheses
//      (fine_alignment.hpp);
//   5. the rejection policy: kept, rejected with a reason, or doubtful
//      (rejection_policy.hpp);
//   6. a kept scan of role Map extends the trajectory and the maps (lines 6-7); a scan
//      of role Track (registered between the dt grid's scans) only the trajectory.
// Which scans to register, recovery after failures and segments are registerSequence's
// (register_sequence.hpp). Differences from the paper:
//  - the merged map is kept in the first used scan's frame (the map frame of
//    docs/contract.md) and the scan is registered into it; the paper transforms the map
//    into each new scan's frame instead, the same registration with the inverse
//    bookkeeping;
//  - T0 is the last pose advanced by the last motion (constant velocity), not the last
//    pose;
//  - the registration target is a bounded voxel map (VoxelMap + removeFarFrom), so the
//    cost of a scan does not grow with the mission.
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/mapping/map_accumulator.hpp"
#include "core/mapping/motion_prediction.hpp"
#include "core/mapping/registration_params.hpp"
#include "core/mapping/rejection_policy.hpp"
#include "core/mapping/scan_record.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_map.hpp"

namespace wl {

// A scan after range crop and sub-sampling (computed off the registration thread).
struct PreparedScan {
  std::size_t index = 0;
  double t = 0;
  std::size_t points_raw = 0, points_used = 0;
  PointCloud sampled;  // at cell_size_m: the fine stage and the map
  PointCloud coarse;   // at the coarse cell: the attitude search and the coarse stage
};
// Range crop [min_range_m, max_scan_range_m] of the finite points, then voxelDownsample at s
// (and at the coarse cell when that is coarser).
PreparedScan prepareScan(const PointCloud& raw, std::size_t index, const RegistrationParams& p);
// A record of the scan before registration: index, time and point counts.
ScanRecord recordFor(const PreparedScan& scan);

// Map: a scan of Algorithm 1's dt grid, merged into the map when kept. Track: registered
// only for its pose (tracking through fast motion between grid scans).
enum class ScanRole { Map, Track };

class OnlineRegistration {
 public:
  explicit OnlineRegistration(RegistrationParams p);
  ~OnlineRegistration();

  // Registers one prepared scan from the motion prediction; returns its record. A kept
  // scan extends trajectory() (and, for role Map, the maps); a rejected one changes nothing.
  // Without keep_doubtful a doubtful registration is not kept either (status Doubtful):
  // the caller shortens the gap and tries again. With demote_doubtful a doubtful
  // registration of role Map is kept as a tracking scan (its pose, not its points: a
  // doubtful scan must not shape the map that later scans are registered to).
  ScanRecord add(const PreparedScan& scan, ScanRole role = ScanRole::Map, bool keep_doubtful = true,
                 bool demote_doubtful = false);
  ScanRecord add(const PointCloud& raw, std::size_t index = 0);
  // The same registration (coarse and fine stages, rejection) from a given start pose
  // instead of the prediction, by default with no attitude search: a global
  // relocalisation's candidate. On success the motion model restarts from this pose.
  ScanRecord addFrom(const PreparedScan& scan, const Pose& start, ScanRole role,
                     bool search_attitude = false);

  // Absorbs a segment registered in its own frame: its map joins this one and its poses,
  // mapped by T_this_segment, follow this trajectory (they must be later than its end).
  void absorb(const OnlineRegistration& segment, const Pose& T_this_segment);

  // The motion model's prediction at time t (trajectory() must not be empty).
  MotionPrediction predict(double t) const { return predictMotion(motion_, t, p_.prediction); }
  const Trajectory& trajectory() const { return trajectory_; }           // every kept scan
  const std::vector<std::size_t>& usedIndices() const { return used_; }  // their indices
  const std::vector<ScanRole>& roles() const { return roles_; }          // and roles
  const VoxelMap& target() const { return target_; }
  const VoxelMap& coarseMap() const { return coarse_map_; }
  // The merged sub-sampled map in the map frame (map.ply).
  PointCloud mergedMap() const { return merged_.cloud(); }
  const RegistrationParams& params() const { return p_; }
  const RejectionPolicy& policy() const { return policy_; }

 private:
  ScanRecord defineMapFrame(const PreparedScan& scan, ScanRecord r, ScanRole role);
  // Steps 2-6 from a prediction; attitude search only when search_attitude.
  ScanRecord registerFrom(const PreparedScan& scan, const MotionPrediction& prediction,
                          bool search_attitude, ScanRole role, bool keep_doubtful,
                          bool demote_doubtful, ScanRecord r);
  void commit(const PreparedScan& scan, const Pose& pose, ScanRole role);
  void rebuildCoarseTarget();

  RegistrationParams p_;
  VoxelMap target_;
  VoxelMap coarse_map_;                            // one point per coarse cell
  std::unique_ptr<IcpCloudTarget> coarse_target_;  // k-d tree over coarse_map_
  MapAccumulator merged_;
  RejectionPolicy policy_;
  Trajectory trajectory_;
  Trajectory motion_;  // the poses the motion model extrapolates (since the last restart)
  std::vector<std::size_t> used_;
  std::vector<ScanRole> roles_;
};

}  // namespace wl
