#include "core/sonar/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"

namespace wl::sonar {

Eigen::Vector3d polarToSonar(double range_m, double bearing_rad, double theta_rad) {
  return range_m * Eigen::Vector3d(std::cos(bearing_rad) * std::cos(theta_rad), std::sin(theta_rad),
                                   std::sin(bearing_rad) * std::cos(theta_rad));
}

double detectionRange(const Ping& ping, double bin, double true_sound_speed_mps) {
  return true_sound_speed_mps > 0 ? ping.binRange(bin, true_sound_speed_mps) : ping.binRange(bin);
}

namespace {

// SE(3) logarithm as (rotation vector w, V^-1 t) and its exponential (Barfoot, State
// Estimation for Robotics, Sec. 7.1.9): exp([w, rho]) = (R(w), V(w) rho).
Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& w) {
  const double a = w.norm();
  const Eigen::Matrix3d W = skew(w);
  if (a < 1e-9) return Eigen::Matrix3d::Identity() + 0.5 * W;
  return Eigen::Matrix3d::Identity() + (1 - std::cos(a)) / (a * a) * W +
         (a - std::sin(a)) / (a * a * a) * W * W;
}

}  // namespace

Pose interpolateSE3(const Pose& a, const Pose& b, double s) {
  const Pose d = a.inverse() * b;
  const Eigen::AngleAxisd aa(d.linear());
  const Eigen::Vector3d w = aa.angle() * aa.axis();
  const Eigen::Vector3d rho = leftJacobian(w).inverse() * d.translation();
  Pose step = Pose::Identity();
  step.linear() = Eigen::AngleAxisd(s * aa.angle(), aa.axis()).toRotationMatrix();
  step.translation() = leftJacobian(s * w) * (s * rho);
  return a * step;
}

PingPoser::PingPoser(const Trajectory& lidar_in_map, const Pose& sonar_to_lidar, PingPoseRule rule,
                     double clock_offset_s, double max_gap_s)
    : trajectory_(lidar_in_map),
      sonar_to_lidar_(sonar_to_lidar),
      rule_(rule),
      clock_offset_s_(clock_offset_s),
      max_gap_s_(max_gap_s) {
  if (!(max_gap_s > 0)) throw UsageError("sonar: the largest pose gap must be positive");
  for (std::size_t i = 1; i < lidar_in_map.size(); ++i)
    if (lidar_in_map[i].t < lidar_in_map[i - 1].t)
      throw UsageError("sonar: the trajectory is not sorted by time");
}

std::optional<Pose> PingPoser::lidarInMap(double ping_t) const {
  const double t = ping_t + clock_offset_s_;
  const auto after = std::lower_bound(trajectory_.begin(), trajectory_.end(), t,
                                      [](const StampedPose& p, double x) { return p.t < x; });
  if (after != trajectory_.end() && after->t == t) return after->pose;
  if (after == trajectory_.begin()) return std::nullopt;  // before the first scan
  const StampedPose& p0 = *(after - 1);
  if (rule_ == PingPoseRule::LastScan) {
    if (t - p0.t > max_gap_s_) return std::nullopt;
    return p0.pose;
  }
  if (after == trajectory_.end()) return std::nullopt;  // after the last scan
  const StampedPose& p1 = *after;
  if (p1.t - p0.t > max_gap_s_) return std::nullopt;
  return interpolateSE3(p0.pose, p1.pose, (t - p0.t) / (p1.t - p0.t));
}

std::optional<Pose> PingPoser::sonarInMap(double ping_t) const {
  const std::optional<Pose> lidar = lidarInMap(ping_t);
  if (!lidar) return std::nullopt;
  return *lidar * sonar_to_lidar_;
}

double WaterPlane::surfaceRange(const Eigen::Vector3d& u) const {
  const double up = u.dot(up_sonar);
  if (!known() || up <= 1e-9) return std::numeric_limits<double>::infinity();
  return depth_m / up;
}

Rejection classifyDetection(const WaterPlane& w, const Eigen::Vector3d& u, double range_m) {
  const double surface = w.surfaceRange(u);
  if (range_m > surface + w.margin_m) return Rejection::SurfaceGhost;
  if (range_m >= surface - w.margin_m) return Rejection::AboveWater;
  return Rejection::None;
}

}  // namespace wl::sonar
