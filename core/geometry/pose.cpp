#include "core/geometry/pose.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

namespace wl {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

Pose poseFromXyzRpyDeg(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy_deg) {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(rpy_deg.z() * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy_deg.y() * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy_deg.x() * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = xyz;
  return p;
}

Eigen::Vector3d rpyDegFromRotation(const Eigen::Matrix3d& R) {
  // R = Rz(yaw) Ry(pitch) Rx(roll)
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(std::cos(pitch)) > 1e-9) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: put everything into yaw
    roll = 0.0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return Eigen::Vector3d(roll, pitch, yaw) / kDeg;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

double rotationAngleDeg(const Eigen::Matrix3d& R) {
  const double c = std::clamp((R.trace() - 1.0) * 0.5, -1.0, 1.0);
  return std::acos(c) / kDeg;
}

double pathLength(const Trajectory& trajectory) {
  double len = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i)
    len += (trajectory[i].pose.translation() - trajectory[i - 1].pose.translation()).norm();
  return len;
}

Pose scaleMotion(const Pose& delta, double ratio) {
  const Eigen::AngleAxisd aa(delta.linear());
  Pose out = Pose::Identity();
  out.linear() = Eigen::AngleAxisd(aa.angle() * ratio, aa.axis()).toRotationMatrix();
  out.translation() = delta.translation() * ratio;
  return out;
}

Pose interpolate(const Trajectory& tr, double t) {
  if (tr.empty()) throw UsageError("interpolate: empty trajectory");
  if (t <= tr.front().t) return tr.front().pose;
  if (t >= tr.back().t) return tr.back().pose;
  auto it = std::upper_bound(tr.begin(), tr.end(), t,
                             [](double v, const StampedPose& s) { return v < s.t; });
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  const double dt = b.t - a.t;
  const double u = dt > 0 ? (t - a.t) / dt : 0.0;
  Pose p = Pose::Identity();
  p.translation() = (1.0 - u) * a.pose.translation() + u * b.pose.translation();
  p.linear() = Eigen::Quaterniond(a.pose.linear())
                   .slerp(u, Eigen::Quaterniond(b.pose.linear()))
                   .toRotationMatrix();
  return p;
}

}  // namespace wl
