#include "core/sim/sea_state.hpp"

#include <algorithm>
#include <cmath>

namespace wl::sim {

double Sinusoids::at(double t_s) const {
  double s = 0;
  for (const auto& k : terms) s += k.amplitude * std::sin(k.omega_rad_s * t_s + k.phase_rad);
  return s;
}

Sinusoids Sinusoids::random(Rng& rng, int n, double sigma, double period_min_s,
                            double period_max_s) {
  Sinusoids s;
  for (int k = 0; k < n; ++k) {
    Term t;
    const double period = rng.uniform(period_min_s, period_max_s);
    t.omega_rad_s = 2.0 * M_PI / period;
    t.phase_rad = rng.uniform(0, 2.0 * M_PI);
    // A sinusoid of amplitude a has variance a^2 / 2; n of them share sigma^2.
    t.amplitude = sigma * std::sqrt(2.0 / n) * rng.uniform(0.6, 1.4);
    s.terms.push_back(t);
  }
  return s;
}

SeaState::SeaState(const SeaParams& p, Rng rng, double duration_s) : p_(p) {
  tide0_m_ = rng.uniform(-0.5, 0.5) * p.tide_range_m;
  current_dir_rad_ = rng.uniform(0, 2.0 * M_PI);
  // Ambient waves for a 3 m kayak with outrigger pontoons: periods of 2-7 s.
  roll_ = Sinusoids::random(rng, 6, p.roll_sigma_deg, 2.0, 6.0);
  pitch_ = Sinusoids::random(rng, 6, p.pitch_sigma_deg, 1.8, 5.0);
  heave_ = Sinusoids::random(rng, 5, p.heave_sigma_m, 2.5, 7.0);
  yaw_ = Sinusoids::random(rng, 3, 1.5, 3.0, 9.0);
  // Current: gusty magnitude and a slowly veering direction (periods of tens of s).
  current_speed_ = Sinusoids::random(rng, 3, 0.18 * p.current_mean_mps, 25.0, 90.0);
  current_dir_ = Sinusoids::random(rng, 2, 0.25, 40.0, 120.0);
  // Ship wakes: a Poisson process (exponential gaps), the first within the first 8 s
  // so short missions see one too.
  double t = rng.uniform(2.0, 8.0);
  while (t < duration_s + 10.0) {
    Wake w;
    w.t0_s = t;
    w.amplitude_deg = rng.uniform(p.wake_amp_min_deg, p.wake_amp_max_deg);
    w.period_s = rng.uniform(1.4, 2.4);
    w.decay_s = rng.uniform(2.0, 4.0);
    w.direction_rad = rng.uniform(0, 2.0 * M_PI);
    w.heave_m = rng.uniform(0.15, 0.35);
    w.push_mps = rng.uniform(0.3, 0.8);
    wakes_.push_back(w);
    const double mean_gap_s = 60.0 / p.wake_rate_per_min;
    t += std::max(6.0, -mean_gap_s * std::log(1.0 - rng.uniform()));
  }
}

double SeaState::waterLevel(double t_s) const {
  return tide0_m_ + p_.tide_rate_m_per_h * t_s / 3600.0;
}

namespace {
// Decaying wake oscillation, 0 before arrival; envelope rises over a quarter period.
double wakeShape(const Wake& w, double t_s) {
  const double dt = t_s - w.t0_s;
  if (dt < 0 || dt > 8 * w.decay_s) return 0;
  const double rise = std::min(1.0, dt / (0.5 * w.period_s));
  return rise * std::exp(-dt / w.decay_s) * std::sin(2.0 * M_PI * dt / w.period_s);
}
}  // namespace

Eigen::Vector2d SeaState::current(double t_s) const {
  const double speed = std::max(0.0, p_.current_mean_mps + current_speed_.at(t_s));
  const double dir = current_dir_rad_ + current_dir_.at(t_s);
  Eigen::Vector2d c = speed * Eigen::Vector2d(std::cos(dir), std::sin(dir));
  for (const auto& w : wakes_) {
    const double s = wakeShape(w, t_s + 0.25 * w.period_s);  // orbital velocity leads
    c += w.push_mps * s * Eigen::Vector2d(std::cos(w.direction_rad), std::sin(w.direction_rad));
  }
  return c;
}

Eigen::Vector3d SeaState::vehicleRollPitchHeave(double t_s, double heading_rad) const {
  double roll = roll_.at(t_s), pitch = pitch_.at(t_s), heave = heave_.at(t_s);
  for (const auto& w : wakes_) {
    const double s = wakeShape(w, t_s);
    if (s == 0) continue;
    // Waves travelling along the heading pitch the vehicle, across it roll it.
    const double rel = w.direction_rad - heading_rad;
    roll += w.amplitude_deg * s * std::sin(rel);
    pitch += w.amplitude_deg * s * std::cos(rel);
    heave += w.heave_m * s;
  }
  return {roll, pitch, heave};
}

nlohmann::json SeaState::toJson() const {
  nlohmann::json wakes = nlohmann::json::array();
  for (const auto& w : wakes_)
    wakes.push_back({{"t0_s", w.t0_s}, {"amplitude_deg", w.amplitude_deg},
                     {"period_s", w.period_s}, {"decay_s", w.decay_s},
                     {"direction_deg", w.direction_rad * 180.0 / M_PI}, {"heave_m", w.heave_m}});
  return {{"current_mean_mps", p_.current_mean_mps},
          {"current_direction_deg", current_dir_rad_ * 180.0 / M_PI},
          {"roll_sigma_deg", p_.roll_sigma_deg},
          {"pitch_sigma_deg", p_.pitch_sigma_deg},
          {"heave_sigma_m", p_.heave_sigma_m},
          {"tide_offset_start_m", tide0_m_},
          {"tide_rate_m_per_h", p_.tide_rate_m_per_h},
          {"wakes", wakes}};
}

}  // namespace wl::sim
