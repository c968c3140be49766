#include "core/mapping/online_registration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/common/stopwatch.hpp"
#include "core/mapping/coarse_alignment.hpp"
#include "core/mapping/fine_alignment.hpp"
#include "core/registration/attitude_search.hpp"
#include "core/registration/voxel_grid.hpp"

namespace wl {
namespace {

// The coarse cell halves until the coarse scan has enough points to constrain a pose (a
// 12 m platform at 1 m cells gives a few dozen); below kMinCoarseStagePoints the coarse
// stage is skipped.
constexpr std::size_t kMinCoarsePoints = 120;
constexpr std::size_t kMinCoarseStagePoints = 50;

}  // namespace

PreparedScan prepareScan(const PointCloud& raw, std::size_t index, const RegistrationParams& p) {
  PreparedScan s;
  s.index = index;
  s.t = raw.timestamp_s;
  s.points_raw = raw.size();
  PointCloud cropped;
  cropped.timestamp_s = raw.timestamp_s;
  cropped.reserve(raw.size());
  const bool inten = raw.hasIntensity();
  if (inten) cropped.intensity.reserve(raw.size());
  const float r2min = static_cast<float>(p.scan.min_range_m * p.scan.min_range_m);
  const float r2max = static_cast<float>(p.scan.max_scan_range_m * p.scan.max_scan_range_m);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Eigen::Vector3f& q = raw.points[i];
    if (!q.allFinite()) continue;
    const float r2 = q.squaredNorm();
    if (r2 < r2min || r2 > r2max) continue;
    cropped.points.push_back(q);
    if (inten) cropped.intensity.push_back(raw.intensity[i]);
  }
  s.points_used = cropped.size();
  if (s.points_used >= std::max<std::size_t>(p.scan.min_points_per_scan, 1))
    s.sampled = voxelDownsample(cropped, p.cell_size_m);
  for (double c = p.coarse.cell_m; c > p.cell_size_m && !s.sampled.empty(); c *= 0.5) {
    s.coarse = voxelDownsample(s.sampled, c);
    if (s.coarse.size() >= kMinCoarsePoints) break;
  }
  if (p.coarse.cell_m > 0 && s.coarse.size() < kMinCoarsePoints) s.coarse = s.sampled;
  return s;
}

OnlineRegistration::OnlineRegistration(RegistrationParams p)
    : p_(std::move(p)),
      target_(p_.map.voxel_m, p_.map.points_per_voxel),
      coarse_map_(std::max(p_.coarse.map_cell_m, 0.01), 1),
      merged_(p_.cell_size_m),
      policy_(p_.rejection) {}

OnlineRegistration::~OnlineRegistration() = default;

ScanRecord OnlineRegistration::add(const PointCloud& raw, std::size_t index) {
  return add(prepareScan(raw, index, p_));
}

ScanRecord recordFor(const PreparedScan& scan) {
  ScanRecord r;
  r.index = scan.index;
  r.t = scan.t;
  r.points_raw = scan.points_raw;
  r.points_used = scan.points_used;
  r.points_sampled = scan.sampled.size();
  return r;
}

ScanRecord OnlineRegistration::add(const PreparedScan& scan, ScanRole role, bool keep_doubtful,
                                   bool demote_doubtful) {
  const auto t0 = std::chrono::steady_clock::now();
  ScanRecord r = recordFor(scan);
  if (scan.points_used < p_.scan.min_points_per_scan || scan.sampled.empty()) {
    r.status = ScanStatus::TooFewPoints;
  } else if (trajectory_.empty()) {
    r = defineMapFrame(scan, r, role);
  } else {
    // Step 1, Sec. 4.2: the prediction, and the vehicle's maximum speed (or acceleration)
    // bounding the displacement since the last pose, hence the correspondence search.
    r = registerFrom(scan, predict(scan.t), /*search_attitude=*/true, role, keep_doubtful,
                     demote_doubtful, r);
  }
  r.wall_ms = msSince(t0);
  return r;
}

ScanRecord OnlineRegistration::addFrom(const PreparedScan& scan, const Pose& start, ScanRole role,
                                       bool search_attitude) {
  const auto t0 = std::chrono::steady_clock::now();
  ScanRecord r = recordFor(scan);
  if (scan.points_used < p_.scan.min_points_per_scan || scan.sampled.empty() ||
      trajectory_.empty()) {
    r.status = ScanStatus::TooFewPoints;
    r.wall_ms = msSince(t0);
    return r;
  }
  // A candidate from outside the motion model: no velocity, and the coarse stage's own
  // bound as the correspondence bound.
  MotionPrediction prediction;
  prediction.t = scan.t;
  prediction.last = trajectory_.back().pose;
  prediction.gap_s = std::max(scan.t - trajectory_.back().t, 0.0);
  prediction.predicted = start;
  prediction.hypotheses = {start};
  prediction.motion_bound_m = std::max(p_.coarse.correspondence_m, p_.fine.correspondence_m);
  prediction.correspondence_m = prediction.motion_bound_m;
  r = registerFrom(scan, prediction, search_attitude, role, /*keep_doubtful=*/true,
                   /*demote_doubtful=*/true, r);
  r.relocalised = true;
  if (hasPose(r.status)) motion_ = {trajectory_.back()};
  r.wall_ms = msSince(t0);
  return r;
}

ScanRecord OnlineRegistration::defineMapFrame(const PreparedScan& scan, ScanRecord r,
                                              ScanRole role) {
  r.converged = true;  // the first kept scan defines the map frame
  r.goodness = 1.0;
  commit(scan, Pose::Identity(), role);
  r.status = role == ScanRole::Map ? ScanStatus::Used : ScanStatus::Tracked;
  return r;
}

ScanRecord OnlineRegistration::registerFrom(const PreparedScan& scan,
                                            const MotionPrediction& prediction,
                                            bool search_attitude, ScanRole role, bool keep_doubtful,
                                            bool demote_doubtful, ScanRecord r) {
  r.registered = true;
  r.bound_m = prediction.correspondence_m;
  const bool coarse = coarse_target_ && scan.coarse.size() >= kMinCoarseStagePoints;
  // Step 2: the attitude search from the rotation hypotheses at the predicted position.
  Pose start = prediction.predicted;
  AttitudeSearchResult attitude;
  const bool searched = coarse && search_attitude && p_.attitude.roll_pitch_deg > 0;
  if (searched) {
    attitude = attitudeSearch(*coarse_target_, scan.coarse, prediction.hypotheses, p_.attitude);
    start = attitude.pose;
  }
  // Step 3: coarse alignment, annealed from the wide bound.
  int iterations = 0;
  if (coarse) {
    IcpParams wide = p_.fine.icp;
    wide.max_correspondence_m = prediction.correspondence_m;
    const CoarseResult c = coarseAlignment(*coarse_target_, scan.coarse, start, prediction,
                                           p_.coarse, wide, p_.fine.correspondence_m);
    start = c.pose;
    iterations += c.iterations;
  }
  // Step 4: fine alignment with the along-track hypotheses.
  const FineResult fine = fineAlignment(target_, scan.sampled, start, prediction, p_.fine);
  iterations += fine.iterations;
  const IcpResult& res = fine.icp;
  r.iterations = iterations;
  r.converged = res.converged;
  r.goodness = res.goodness;
  r.residual_m = res.residual_rmse_m;
  r.overlap = res.overlap;
  r.degeneracy = res.degeneracy;
  r.correspondences = res.correspondences;
  const Pose correction = prediction.predicted.inverse() * res.transform;
  r.correction_m = correction.translation().norm();
  r.correction_deg = rotationAngleDeg(correction.linear());
  r.correction_xyz_m = res.transform.translation() - prediction.predicted.translation();
  r.free_axis = res.degenerate_axis;
  // Step 5: the rejection policy. The best fit within the motion bound (only asked for a
  // result beyond it): the fine stage from the predicted position with the searched
  // attitude when it stays within the bound, else the fit at that start itself.
  const Verdict v =
      policy_.judge(fine, correction, prediction, searched ? &attitude : nullptr, [&] {
        Pose from = prediction.predicted;
        if (searched) from.linear() = attitude.pose.linear();
        IcpParams at = p_.fine.icp;
        at.max_correspondence_m = fineBound(prediction, p_.fine);
        at.max_iterations = 0;
        double best = icp(target_, scan.sampled, from, at).overlap;
        const FineResult alt = fineAlignment(target_, scan.sampled, from, prediction, p_.fine);
        const double moved =
            (prediction.predicted.inverse() * alt.icp.transform).translation().norm();
        if (!alt.failed && moved <= prediction.correspondence_m)
          best = std::max(best, alt.icp.overlap);
        return best;
      });
  r.doubtful = v.doubtful;
  if (v.status != ScanStatus::Used || (v.doubtful && !keep_doubtful)) {
    r.status = v.status != ScanStatus::Used ? v.status : ScanStatus::Doubtful;
    return r;
  }
  // Step 6, Algorithm 1 lines 6-7: MergedData = MergedData U T P'.
  if (v.doubtful && demote_doubtful) role = ScanRole::Track;
  policy_.accepted(res, v.doubtful, role == ScanRole::Map);
  commit(scan, res.transform, role);
  r.status = role == ScanRole::Map ? ScanStatus::Used : ScanStatus::Tracked;
  return r;
}

void OnlineRegistration::commit(const PreparedScan& scan, const Pose& pose, ScanRole role) {
  trajectory_.push_back({scan.t, pose});
  motion_.push_back({scan.t, pose});
  used_.push_back(scan.index);
  roles_.push_back(role);
  if (role != ScanRole::Map) return;
  target_.insert(scan.sampled, pose);
  target_.removeFarFrom(pose.translation(), p_.map.radius_m);
  if (p_.coarse.cell_m > 0) {
    coarse_map_.insert(scan.sampled, pose);
    coarse_map_.removeFarFrom(pose.translation(), p_.map.radius_m);
    rebuildCoarseTarget();
  }
  merged_.add(scan.sampled, pose);
}

void OnlineRegistration::rebuildCoarseTarget() {
  coarse_target_ =
      std::make_unique<IcpCloudTarget>(coarse_map_.pointCloud(), p_.fine.icp.normal_neighbours,
                                       p_.coarse.metric == IcpMetric::PointToPlane);
}

void OnlineRegistration::absorb(const OnlineRegistration& segment, const Pose& T) {
  if (segment.trajectory_.empty()) return;
  target_.insert(segment.target_.pointCloud(), T);
  if (p_.coarse.cell_m > 0) {
    coarse_map_.insert(segment.coarse_map_.pointCloud(), T);
    rebuildCoarseTarget();
  }
  merged_.add(segment.mergedMap(), T);
  for (std::size_t k = 0; k < segment.trajectory_.size(); ++k) {
    trajectory_.push_back({segment.trajectory_[k].t, T * segment.trajectory_[k].pose});
    used_.push_back(segment.used_[k]);
    roles_.push_back(segment.roles_[k]);
  }
  motion_.clear();
  for (const StampedPose& s : segment.motion_) motion_.push_back({s.t, T * s.pose});
}

}  // namespace wl
