#pragma once
// The sea: tide (water level over the mission), currents, wave-driven roll / pitch /
// heave as sums of sinusoids with random phases (a discretised wave spectrum), and
// ship wakes (short bursts of larger, decaying oscillation). Everything is a pure
// function of time once drawn from the seed.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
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
  static Sinusoids random(Rng& rng, int n, double sigma, double period_min_s, double period_max_s);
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

// Everything the sea state of one mission is drawn from (defaults: the rough state,
// seaStateProfile("rough")). Period ranges are those of the sinusoid terms.
struct SeaParams {
  double current_mean_mps = 1.5;  // drawn per mission from the profile's range
  // Vehicle response to the ambient waves: standard deviations and term periods.
  double roll_sigma_deg = 3.5, roll_period_min_s = 2.0, roll_period_max_s = 6.0;
  double pitch_sigma_deg = 2.5, pitch_period_min_s = 1.8, pitch_period_max_s = 5.0;
  double heave_sigma_m = 0.12, heave_period_min_s = 2.5, heave_period_max_s = 7.0;
  double yaw_sigma_deg = 1.5, yaw_period_min_s = 3.0, yaw_period_max_s = 9.0;
  double wake_rate_per_min = 2.0;                       // ship wakes per minute
  double wake_amp_min_deg = 10, wake_amp_max_deg = 20;  // steep wakes on a 3 m kayak
  double wake_heave_min_m = 0.15, wake_heave_max_m = 0.35;
  double wake_push_min_mps = 0.3, wake_push_max_mps = 0.8;  // orbital velocity
  double tide_range_m = 1.2;       // tide offset at the start drawn in +-range/2
  double tide_rate_m_per_h = 0.4;  // water level change over the mission
};

// A named sea state (docs/sim.md has the table and the reasons): the ranges a mission's
// sea is drawn from and how the kayak is driven in it. "rough" is the default.
struct SeaStateProfile {
  std::string name;
  double current_mean_min_mps = 0, current_mean_max_mps = 0;
  SeaParams sea;                   // current_mean_mps is drawn from the range above
  double max_turn_rate_deg_s = 0;  // the vehicle controller's turn-rate limit
  double speed_factor = 1.0;       // scales the scene's planned speed over ground
  nlohmann::json toJson() const;   // the profile's name and every range (truth.json)
};

// The sea state simulated when none is named: the seed paper's conditions.
inline constexpr const char* kDefaultSeaState = "rough";
// "calm", "moderate", "rough", mildest first.
const std::vector<std::string>& seaStateNames();
// The named profile; UsageError naming the value and the allowed names otherwise.
const SeaStateProfile& seaStateProfile(const std::string& name);

class SeaState {
 public:
  SeaState(const SeaParams& p, Rng rng, double duration_s);

  double waterLevel(double t_s) const;        // world z of the water surface
  Eigen::Vector2d current(double t_s) const;  // world current at the vehicle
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
