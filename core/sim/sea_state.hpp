#pragma once
// The sea: tide (water level over the mission), currents, wave-driven roll / pitch /
// heave as sums of sinusoids with random phases (a discretised wave spectrum), and
// ship wakes (short bursts of larger, decaying oscillation). Everything is a pure
// function of time once drawn from the seed.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/sim/rng.hpp"

namespace wl::sim {

// sum_k a_k sin(w_k t + p_k)
struct Sinusoids {
  struct Term {
    double amplitude = 0, omega_rad_s = 0, phase_rad = 0;
  };
  std::vector<Term> terms;
  double at(double t_s) const;
  // n terms with periods in [period_min_s, period_max_s] and total standard deviation
  // sigma (each term a_k = sigma * sqrt(2 / n) with random scatter, so the sum has
  // roughly that standard deviation).
  static Sinusoids random(Rng& rng, int n, double sigma, double period_min_s,
                          double period_max_s);
};

struct Wake {
  double t0_s = 0;           // arrival time
  double amplitude_deg = 0;  // peak roll/pitch amplitude
  double period_s = 2;       // short, steep wake waves
  double decay_s = 3;        // exponential decay time
  double direction_rad = 0;  // world direction the wake waves travel to
  double heave_m = 0;        // peak heave amplitude
  double push_mps = 0;       // horizontal push (orbital velocity) on a small vehicle
};

struct SeaParams {
  double current_mean_mps = 1.5;       // 1-2 m/s (seed paper: ~2 m/s at Selat Pauh)
  double roll_sigma_deg = 3.5;         // vehicle response to the ambient waves
  double pitch_sigma_deg = 2.5;
  double heave_sigma_m = 0.12;
  double wake_rate_per_min = 2.0;      // ship wakes per minute
  double wake_amp_min_deg = 10, wake_amp_max_deg = 20;  // steep wakes on a 3 m kayak
  double tide_range_m = 1.2;           // tide offset at the start drawn in +-range/2
  double tide_rate_m_per_h = 0.4;      // water level change over the mission
};

class SeaState {
 public:
  SeaState(const SeaParams& p, Rng rng, double duration_s);

  double waterLevel(double t_s) const;                 // world z of the water surface
  Eigen::Vector2d current(double t_s) const;           // world current at the vehicle
  // Small vehicle response: roll, pitch (degrees; vehicle frame) and heave (m) for a
  // vehicle heading heading_rad (wake components project on the heading).
  Eigen::Vector3d vehicleRollPitchHeave(double t_s, double heading_rad) const;
  double yawWaveDeg(double t_s) const { return yaw_.at(t_s); }
  const std::vector<Wake>& wakes() const { return wakes_; }
  nlohmann::json toJson() const;

 private:
  SeaParams p_;
  double tide0_m_ = 0;
  double current_dir_rad_ = 0;
  Sinusoids roll_, pitch_, heave_, yaw_, current_speed_, current_dir_;
  std::vector<Wake> wakes_;
};

}  // namespace wl::sim
