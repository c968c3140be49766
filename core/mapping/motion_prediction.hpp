#pragma once
// Step 1 of each registration (Algorithm 1 line 4, Sec. 4.2): the pose predicted at the
// scan's time from the registered poses before it, the rotation hypotheses the attitude
// search starts from, and the motion bound: how far from the prediction the vehicle can
// physically be, which bounds the correspondence search.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/mapping/registration_params.hpp"

namespace wl {

struct MotionPrediction {
  double t = 0;      // the scan's time
  double gap_s = 0;  // since the last registered pose
  bool have_velocity = false;
  Pose last = Pose::Identity();       // the last registered pose
  Pose predicted = Pose::Identity();  // the last pose advanced by the last motion
  // predicted, and with a velocity the same position with the other rotation hypothesis
  // (last rotation kept / extrapolated).
  std::vector<Pose> hypotheses;
  // max_speed * gap, or with a velocity the smaller max_accel * gap^2: the largest
  // displacement from the prediction the vehicle can make (Sec. 4.2).
  double motion_bound_m = 0;
  double correspondence_m = 0;  // motion_bound_m + correspondence_margin_m
  // Rotation rate of the last motion (deg/s, magnitude), and its part about the map's z
  // axis (the first scan's vertical, up to the waves' tilt): the turn rate. Roll and pitch
  // oscillate within the attitude search's range; a turn accumulates beyond it.
  double rotation_rate_deg_s = 0;
  double yaw_rate_deg_s = 0;
  // Unit direction of travel (predicted - last position), zero when not moving.
  Eigen::Vector3d along = Eigen::Vector3d::Zero();
};

// The motion of the last poses over a span comparable to the gap (the latest pose at
// least half the gap before the last one), extrapolated over at most 3 such spans (a
// wrong velocity must not run on after rejections). poses must not be empty.
MotionPrediction predictMotion(const Trajectory& poses, double t, const PredictionParams& p);

}  // namespace wl
