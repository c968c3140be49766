#pragma once
// The surface vehicle (a 3 m kayak like the seed paper's SCOUT ASV, Sec. 3): a
// path-following controller (pure pursuit in the structure frame plus feed-forward of
// the structure's drift and of a lagged current estimate) drives it around the
// scene's planned loop while the current pushes it off course; waves and wakes roll,
// pitch and heave it. Integrated at 100 Hz; poses are interpolated in between.
#include <Eigen/Geometry>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/sim/scene.hpp"
#include "core/sim/sea_state.hpp"

namespace wl::sim {

struct VehicleParams {
  double max_water_speed_mps = 3.2;  // 245 N thruster on a 90 kg kayak
  double speed_time_constant_s = 1.5;
  double max_turn_rate_deg_s = 35;
  double lookahead_m = 4.0;
  double current_estimate_lag_s = 6.0;  // how fast the controller learns the current
};

class VehicleTrack {
 public:
  static VehicleTrack simulate(const Scene& scene, const SeaState& sea, double duration_s,
                               const VehicleParams& p = {});
  // T_world_vehicle at t (vehicle frame: x forward, y port, z up, origin on the waterline).
  Pose at(double t_s) const;
  double maxCrossTrackM() const { return max_cross_track_m_; }
  double meanCrossTrackM() const { return mean_cross_track_m_; }
  double pathLengthM() const { return path_length_m_; }
  double maxRollDeg() const;  // over the samples
  double maxTiltDeg() const;  // worst angle between the vehicle z axis and the vertical

 private:
  struct Sample {
    double x, y, heading;  // heading unwrapped, radians
  };
  const SeaState* sea_ = nullptr;
  double dt_s_ = 0.01;
  std::vector<Sample> samples_;
  double max_cross_track_m_ = 0, mean_cross_track_m_ = 0, path_length_m_ = 0;
};

}  // namespace wl::sim
