#include "core/mapping/motion_prediction.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace wl {
namespace {

struct LastMotion {
  Pose extrapolated;  // the last pose advanced by the motion over the gap
  Pose delta;         // the motion over `span_s`
  double span_s = 0;
};

// The motion from the latest pose at least max(half the gap, min_span_s) before the last
// one to the last one.
std::optional<LastMotion> lastMotion(const Trajectory& poses, double t, const PredictionParams& p,
                                     double min_span_s) {
  if (!p.constant_velocity || poses.size() < 2) return std::nullopt;
  const StampedPose& b = poses.back();
  std::size_t ia = poses.size() - 2;
  const double span_min = std::max(0.5 * (t - b.t), min_span_s);
  while (ia > 0 && b.t - poses[ia].t < span_min) --ia;
  const StampedPose& a = poses[ia];
  const double span = b.t - a.t;
  if (!(span > 1e-9)) return std::nullopt;
  LastMotion m;
  m.delta = a.pose.inverse() * b.pose;
  m.span_s = span;
  const double ratio = std::clamp((t - b.t) / span, 0.0, 3.0);
  m.extrapolated = b.pose * scaleMotion(m.delta, ratio);
  return m;
}

}  // namespace

MotionPrediction predictMotion(const Trajectory& poses, double t, const PredictionParams& p) {
  MotionPrediction m;
  m.t = t;
  m.last = poses.back().pose;
  m.gap_s = std::max(t - poses.back().t, 0.0);
  const std::optional<LastMotion> cv = lastMotion(poses, t, p, 0.0);
  m.have_velocity = cv.has_value();
  m.predicted = m.last;
  if (cv) {
    // The translation of the motion, and its rotation only with predict_rotation
    // (rolling seas reverse the roll within seconds).
    if (p.predict_rotation)
      m.predicted = cv->extrapolated;
    else
      m.predicted.translation() = cv->extrapolated.translation();
    // Without predict_heave the height along the map's z (the first scan's axis, within
    // its tilt) is kept: the heave reverses within 2-7 s, and where the view leaves the
    // height free ICP keeps the predicted one (docs/registration.md, "Prediction").
    if (!p.predict_heave) {
      m.predicted.translation().z() = m.last.translation().z();
    } else if (p.heave_span_s > cv->span_s) {
      // The height from the motion over at least heave_span_s, kept while the poses span
      // less: at the sensor's rate the height change between two poses is mostly their
      // errors, and where the view leaves the height free ICP returns the predicted one, so
      // a height error e_k extrapolated over one 0.1 s span predicts 2 e_k - e_{k-1}.
      const std::optional<LastMotion> slow = lastMotion(poses, t, p, p.heave_span_s);
      m.predicted.translation().z() = slow && slow->span_s >= p.heave_span_s - 1e-6
                                          ? slow->extrapolated.translation().z()
                                          : m.last.translation().z();
    }
    m.rotation_rate_deg_s = rotationAngleDeg(cv->delta.linear()) / cv->span_s;
    // The increment in the map frame, R_b R_a^T = R_last (R_a^T R_b) R_last^T.
    const Eigen::AngleAxisd inc(
        Eigen::Matrix3d(m.last.linear() * cv->delta.linear() * m.last.linear().transpose()));
    m.yaw_rate_deg_s = std::abs(inc.angle() * inc.axis().z()) * 180.0 / M_PI / cv->span_s;
  }
  m.hypotheses.push_back(m.predicted);
  if (cv) {
    Pose other = m.predicted;
    other.linear() = p.predict_rotation ? Eigen::Matrix3d(m.last.linear())
                                        : Eigen::Matrix3d(cv->extrapolated.linear());
    m.hypotheses.push_back(other);
  }
  m.motion_bound_m = p.max_speed_mps * m.gap_s;
  if (m.have_velocity)
    m.motion_bound_m = std::min(m.motion_bound_m, p.max_accel_mps2 * m.gap_s * m.gap_s);
  m.correspondence_m = m.motion_bound_m + p.correspondence_margin_m;
  const Eigen::Vector3d along = m.predicted.translation() - m.last.translation();
  if (along.norm() > 1e-3) m.along = along.normalized();
  return m;
}

}  // namespace wl
