#include "core/sim/vehicle.hpp"

#include <algorithm>
#include <cmath>

namespace wl::sim {

namespace {

Eigen::Vector2d rot2(double a, const Eigen::Vector2d& v) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

// Planar part of T_world_structure: (x, y, yaw).
Eigen::Vector3d planarPose(const Scene& scene, const SeaState& sea, double t) {
  const Pose p = scene.motion.at(t, sea.waterLevel(t));
  const Eigen::Vector3d x_axis = p.linear().col(0);
  return {p.translation().x(), p.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

// Closed polyline with arc-length parametrisation.
struct Loop {
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> s;  // arc length at each vertex; s.back() = total
  explicit Loop(const std::vector<Eigen::Vector2d>& p) : pts(p) {
    pts.push_back(p.front());
    s.push_back(0);
    for (std::size_t i = 1; i < pts.size(); ++i)
      s.push_back(s.back() + (pts[i] - pts[i - 1]).norm());
  }
  double total() const { return s.back(); }
  Eigen::Vector2d point(double arc) const {
    arc = std::fmod(arc, total());
    if (arc < 0) arc += total();
    const auto it = std::upper_bound(s.begin(), s.end(), arc);
    const std::size_t i =
        std::min<std::size_t>(std::max<std::ptrdiff_t>(it - s.begin(), 1), s.size() - 1);
    const double seg = s[i] - s[i - 1];
    const double u = seg > 0 ? (arc - s[i - 1]) / seg : 0;
    return pts[i - 1] + u * (pts[i] - pts[i - 1]);
  }
  // Closest point's arc length, searching a window ahead of `from` (progress is monotonic).
  double project(const Eigen::Vector2d& q, double from, double window, double* dist) const {
    double best = from, best_d = 1e300;
    for (double a = from; a <= from + window; a += 0.05) {
      const double d = (point(a) - q).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = a;
      }
    }
    *dist = std::sqrt(best_d);
    return best;
  }
};

}  // namespace

VehicleTrack VehicleTrack::simulate(const Scene& scene, const SeaState& sea, double duration_s,
                                    const VehicleParams& p) {
  VehicleTrack track;
  track.sea_ = &sea;
  const double dt = track.dt_s_;
  const Loop loop(scene.path_xy_m);
  const double U = scene.speed_mps;

  Eigen::Vector3d sp = planarPose(scene, sea, 0);
  Eigen::Vector2d pos = sp.head<2>() + rot2(sp.z(), loop.point(0));
  const Eigen::Vector2d dir0 = rot2(sp.z(), loop.point(1.0) - loop.point(0)).normalized();
  double heading = std::atan2(dir0.y(), dir0.x());
  double speed = U;
  Eigen::Vector2d current_est = sea.current(0);
  double arc = 0, cross_sum = 0;
  const auto n = static_cast<std::size_t>(std::ceil(duration_s / dt)) + 2;
  track.samples_.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = k * dt;
    track.samples_.push_back({pos.x(), pos.y(), heading});
    // Guidance in the structure frame.
    const Eigen::Vector3d s_now = planarPose(scene, sea, t);
    const Eigen::Vector3d s_next = planarPose(scene, sea, t + dt);
    const Eigen::Vector2d structure_vel = (s_next.head<2>() - s_now.head<2>()) / dt;
    const Eigen::Vector2d q = rot2(-s_now.z(), pos - s_now.head<2>());
    double cross = 0;
    arc = loop.project(q, arc, 3.0, &cross);
    cross_sum += cross;
    track.max_cross_track_m_ = std::max(track.max_cross_track_m_, cross);
    const Eigen::Vector2d look = loop.point(arc + p.lookahead_m);
    Eigen::Vector2d dir_s = look - q;
    if (dir_s.norm() > 1e-6) dir_s.normalize();
    const Eigen::Vector2d v_ground = rot2(s_now.z(), U * dir_s) + structure_vel;
    // Command through the water: cancel the estimated current.
    Eigen::Vector2d v_cmd = v_ground - current_est;
    if (v_cmd.norm() > p.max_water_speed_mps) v_cmd *= p.max_water_speed_mps / v_cmd.norm();
    const double want = std::atan2(v_cmd.y(), v_cmd.x());
    double err = std::remainder(want - heading, 2.0 * M_PI);
    const double max_turn = p.max_turn_rate_deg_s * M_PI / 180 * dt;
    heading += std::clamp(err, -max_turn, max_turn);
    speed += (v_cmd.norm() * std::max(0.0, std::cos(err)) - speed) * dt / p.speed_time_constant_s;
    // Motion over ground: own speed along the heading plus the true current.
    const Eigen::Vector2d c = sea.current(t);
    pos += dt * (speed * Eigen::Vector2d(std::cos(heading), std::sin(heading)) + c);
    current_est += (c - current_est) * dt / p.current_estimate_lag_s;
    if (k > 0) {
      const auto& a = track.samples_[k - 1];
      track.path_length_m_ += std::hypot(a.x - track.samples_[k].x, a.y - track.samples_[k].y);
    }
  }
  track.mean_cross_track_m_ = cross_sum / static_cast<double>(n);
  return track;
}

Pose VehicleTrack::at(double t_s) const {
  const double f = std::clamp(t_s / dt_s_, 0.0, static_cast<double>(samples_.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(f), samples_.size() - 2);
  const double u = f - static_cast<double>(i);
  const Sample& a = samples_[i];
  const Sample& b = samples_[i + 1];
  const double x = a.x + u * (b.x - a.x), y = a.y + u * (b.y - a.y);
  const double heading = a.heading + u * (b.heading - a.heading);
  const Eigen::Vector3d rph = sea_->vehicleRollPitchHeave(t_s, heading);
  const double yaw_deg = heading * 180.0 / M_PI + sea_->yawWaveDeg(t_s);
  return poseFromXyzRpyDeg({x, y, sea_->waterLevel(t_s) + rph.z()}, {rph.x(), rph.y(), yaw_deg});
}

double VehicleTrack::maxTiltDeg() const {
  double m = 0;
  for (std::size_t i = 0; i < samples_.size(); i += 5) {
    const Eigen::Vector3d rph = sea_->vehicleRollPitchHeave(i * dt_s_, samples_[i].heading);
    // z axis of Ry(pitch) Rx(roll) against the vertical: cos(tilt) = cos(roll) cos(pitch).
    const double c = std::cos(rph.x() * M_PI / 180) * std::cos(rph.y() * M_PI / 180);
    m = std::max(m, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI);
  }
  return m;
}

double VehicleTrack::maxRollDeg() const {
  double m = 0;
  for (std::size_t i = 0; i < samples_.size(); i += 5) {
    const Eigen::Vector3d rph = sea_->vehicleRollPitchHeave(i * dt_s_, samples_[i].heading);
    m = std::max(m, std::abs(rph.x()));
  }
  return m;
}

}  // namespace wl::sim
