#pragma once
// Rigid poses and trajectories. A pose maps points from a sensor frame into the map
// frame: p_map = pose * p_sensor.
#include <Eigen/Geometry>
#include <vector>

namespace wl {

using Pose = Eigen::Isometry3d;

struct StampedPose {
  double t = 0.0;  // seconds
  Pose pose = Pose::Identity();
};

using Trajectory = std::vector<StampedPose>;

// Pose from translation (m) and roll/pitch/yaw (degrees), R = Rz(yaw) Ry(pitch) Rx(roll).
Pose poseFromXyzRpyDeg(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy_deg);
// Inverse of poseFromXyzRpyDeg: roll, pitch, yaw in degrees.
Eigen::Vector3d rpyDegFromRotation(const Eigen::Matrix3d& R);
// The cross-product matrix [v]x: skew(v) * u = v.cross(u).
Eigen::Matrix3d skew(const Eigen::Vector3d& v);
// Rotation angle of R in degrees (0..180).
double rotationAngleDeg(const Eigen::Matrix3d& R);
// Total length of the translation path, metres.
double pathLength(const Trajectory& trajectory);
// A relative motion scaled by `ratio`: translation linearly, rotation angle linearly about
// the same axis (constant-velocity extrapolation over another interval, step limiting).
Pose scaleMotion(const Pose& delta, double ratio);
// Pose at time t by linear interpolation of translation and slerp of rotation;
// clamps to the ends. trajectory must be sorted by t and non-empty.
Pose interpolate(const Trajectory& trajectory, double t);

}  // namespace wl
