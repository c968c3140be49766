#pragma once
// What happened to one scan the registration looked at: used, or rejected with a reason,
// and the ICP figures of its registration (report.json `scans_detail[]`).
#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wl {

enum class ScanStatus {
  Used,               // registered and merged into the map
  TooFewPoints,       // sky-looking scan (seed paper Sec. 6): fewer than min_points_per_scan
  NotConverged,       // ICP did not converge (or had too few correspondences)
  LowGoodness,        // ICP goodness below min_goodness
  ImplausibleJump,    // ICP moved farther than max_jump_m / max_rotation_deg from the prediction
  NoPose,             // given trajectory (trajectory_file) has no pose at the scan's time stamp
  HighResidual,       // fine-stage residual > max_residual_ratio x the recent used scans' median
  Tracked,            // registered between the dt grid's scans: carries a pose, not in the map
  BeyondMotionBound,  // moved farther than the motion bound without a clearly better fit
  UnjoinedSegment,    // registered in a segment that was never joined to the map
  LowOverlap,         // less of the scan on the map than min_overlap_share x the recent scans'
  Doubtful,           // a doubtful registration over a long gap, not kept (registered again
                      // once a tracking scan has shortened the gap)
};

// "used", "too_few_points", "not_converged", "low_goodness", "implausible_jump",
// "no_pose", "high_residual", "tracked", "beyond_motion_bound", "unjoined_segment",
// "low_overlap", "doubtful".
const char* scanStatusName(ScanStatus s);
// Used or Tracked: the scan has a pose in trajectory.tum.
inline bool hasPose(ScanStatus s) { return s == ScanStatus::Used || s == ScanStatus::Tracked; }
ScanStatus scanStatusFromName(const std::string& name);  // throws wl::Error when unknown

struct ScanRecord {
  std::size_t index = 0;  // index in the ScanSequence
  double t = 0;           // scan time stamp, s
  ScanStatus status = ScanStatus::Used;
  std::size_t points_raw = 0;      // returns in the file
  std::size_t points_used = 0;     // after range crop
  std::size_t points_sampled = 0;  // after sub-sampling at s
  bool registered = false;         // ICP ran (false for the first scan and too-few-points)
  int iterations = 0;              // every ICP pass together (coarse, fine, hypotheses)
  bool converged = false;
  double goodness = 0, residual_m = 0, overlap = 0, degeneracy = 0;
  std::size_t correspondences = 0;
  double bound_m = 0;         // correspondence bound of the first pass
  double correction_m = 0;    // |ICP result - prediction|, translation
  double correction_deg = 0;  // same, rotation angle
  // The same translation in the map frame (result - prediction), and the direction of
  // translation the final correspondences constrain least (map frame, unit; zero when the
  // fine stage had too few planes to tell): a correction mostly along it is one no surface
  // of the view supports.
  Eigen::Vector3d correction_xyz_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d free_axis = Eigen::Vector3d::Zero();
  double wall_ms = 0;        // sub-sampling + ICP + map update
  int attempts = 1;          // registrations of this scan (a doubtful one is retried
                             // after a tracking scan shortened the gap)
  bool doubtful = false;     // the last registration was doubtful (docs/registration.md)
  bool relocalised = false;  // registered from a global relocalisation
  int segment = 0;           // 0: the main map; k > 0: the k-th segment started after a loss
};

nlohmann::json toJson(const ScanRecord& r);
ScanRecord scanRecordFromJson(const nlohmann::json& j);

// report.json `scans`: available, read, used (merged into the map: Algorithm 1's dt
// grid), tracked (registered between them for their pose only), rejected and
// rejected_by_reason (every reason, zeros included).
nlohmann::json scanSummaryJson(const std::vector<ScanRecord>& scans, std::size_t available);
// report.json `icp`: registrations, and the means of goodness, iterations, residual and
// the converged share over them.
nlohmann::json icpSummaryJson(const std::vector<ScanRecord>& scans);

}  // namespace wl
