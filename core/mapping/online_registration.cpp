#include "core/mapping/online_registration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/registration/voxel_grid.hpp"

namespace wl {
namespace {

// Scales a relative motion by `ratio` (translation linearly, rotation angle linearly
// about the same axis): the constant-velocity extrapolation over a different interval.
Pose scaleMotion(const Pose& delta, double ratio) {
  Eigen::AngleAxisd aa(delta.linear());
  Pose out = Pose::Identity();
  out.linear() = Eigen::AngleAxisd(aa.angle() * ratio, aa.axis()).toRotationMatrix();
  out.translation() = delta.translation() * ratio;
  return out;
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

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
  const float r2min = static_cast<float>(p.min_range_m * p.min_range_m);
  const float r2max = static_cast<float>(p.max_range_m * p.max_range_m);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Eigen::Vector3f& q = raw.points[i];
    if (!q.allFinite()) continue;
    const float r2 = q.squaredNorm();
    if (r2 < r2min || r2 > r2max) continue;
    cropped.points.push_back(q);
    if (inten) cropped.intensity.push_back(raw.intensity[i]);
  }
  s.points_used = cropped.size();
  if (s.points_used >= std::max<std::size_t>(p.min_points_per_scan, 1))
    s.sampled = voxelDownsample(cropped, p.cell_size_m);
  if (p.coarse_cell_m > p.cell_size_m && !s.sampled.empty())
    s.coarse = voxelDownsample(s.sampled, p.coarse_cell_m);
  return s;
}

OnlineRegistration::OnlineRegistration(RegistrationParams p)
    : p_(std::move(p)), target_(p_.map_voxel_m, p_.map_points_per_voxel), merged_(p_.cell_size_m) {}

Pose OnlineRegistration::predict(double t) const {
  const Pose& last = trajectory_.back().pose;
  if (!p_.constant_velocity || trajectory_.size() < 2) return last;
  const StampedPose& a = trajectory_[trajectory_.size() - 2];
  const StampedPose& b = trajectory_.back();
  const double span = b.t - a.t;
  if (!(span > 1e-9)) return last;
  // Extrapolating over long gaps (after rejections) amplifies a wrong velocity: cap it.
  const double ratio = std::clamp((t - b.t) / span, 0.0, 3.0);
  return last * scaleMotion(a.pose.inverse() * b.pose, ratio);
}

ScanRecord OnlineRegistration::add(const PointCloud& raw, std::size_t index) {
  return add(prepareScan(raw, index, p_));
}

ScanRecord OnlineRegistration::add(const PreparedScan& scan) {
  const auto t0 = std::chrono::steady_clock::now();
  ScanRecord r;
  r.index = scan.index;
  r.t = scan.t;
  r.points_raw = scan.points_raw;
  r.points_used = scan.points_used;
  r.points_sampled = scan.sampled.size();
  if (scan.points_used < p_.min_points_per_scan || scan.sampled.empty()) {
    r.status = ScanStatus::TooFewPoints;
    r.wall_ms = msSince(t0);
    return r;
  }
  Pose pose = Pose::Identity();
  if (!trajectory_.empty()) {
    // Sec. 4.2: the vehicle's maximum speed bounds the displacement since the last good
    // scan, hence the correspondence search. The margin covers range noise and the
    // extra displacement of far points under a small rotation.
    const double gap_s = std::max(scan.t - trajectory_.back().t, 0.0);
    const bool have_velocity = p_.constant_velocity && trajectory_.size() >= 2;
    const Pose predicted = predict(scan.t);
    double bound = p_.max_speed_mps * gap_s;
    if (have_velocity) bound = std::min(bound, p_.max_accel_mps2 * gap_s * gap_s);
    IcpParams ip = p_.icp;
    ip.max_correspondence_m = bound + p_.correspondence_margin_m;
    r.bound_m = ip.max_correspondence_m;
    // Pass 1: wide bound, coarse source. Pass 2: tight bound, the whole sub-sampled scan.
    const PointCloud& first = scan.coarse.size() >= 50 ? scan.coarse : scan.sampled;
    IcpResult res = icp(target_, first, predicted, ip);
    int iterations = res.iterations;
    bool failed = !res.converged && res.iterations < ip.max_iterations;
    const bool two_pass = p_.fine_correspondence_m > 0 && &first != &scan.sampled;
    if (!failed && (two_pass || (p_.fine_correspondence_m > 0 &&
                                 p_.fine_correspondence_m < ip.max_correspondence_m))) {
      IcpParams fine = ip;
      fine.max_correspondence_m = std::min(p_.fine_correspondence_m, ip.max_correspondence_m);
      res = icp(target_, scan.sampled, res.transform, fine);
      iterations += res.iterations;
      failed = !res.converged && res.iterations < fine.max_iterations;
    }
    r.registered = true;
    r.iterations = iterations;
    r.converged = res.converged;
    r.goodness = res.goodness;
    r.residual_m = res.residual_rmse_m;
    r.overlap = res.overlap;
    r.degeneracy = res.degeneracy;
    r.correspondences = res.correspondences;
    const Pose correction = predicted.inverse() * res.transform;
    r.correction_m = correction.translation().norm();
    r.correction_deg = rotationAngleDeg(correction.linear());
    if (failed || res.correspondences < 10) {
      r.status = ScanStatus::NotConverged;
    } else if (res.goodness < p_.min_goodness) {
      r.status = ScanStatus::LowGoodness;
    } else if (r.correction_m > p_.max_jump_m || r.correction_deg > p_.max_rotation_deg) {
      r.status = ScanStatus::ImplausibleJump;
    }
    if (r.status != ScanStatus::Used) {
      r.wall_ms = msSince(t0);
      return r;
    }
    pose = res.transform;
  } else {
    r.converged = true;  // the first used scan defines the map frame
    r.goodness = 1.0;
  }
  // Algorithm 1 lines 6-7: MergedData = MergedData U T P'.
  target_.insert(scan.sampled, pose);
  target_.removeFarFrom(pose.translation(), p_.map_radius_m);
  merged_.add(scan.sampled, pose);
  trajectory_.push_back({scan.t, pose});
  used_.push_back(scan.index);
  r.wall_ms = msSince(t0);
  return r;
}

}  // namespace wl
