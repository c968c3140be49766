#include "core/sim/sea_state.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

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
  // Ambient waves for a 3 m kayak with outrigger pontoons. The number of terms is the
  // same in every sea state, so the states differ in values, not in draws.
  roll_ = Sinusoids::random(rng, 6, p.roll_sigma_deg, p.roll_period_min_s, p.roll_period_max_s);
  pitch_ = Sinusoids::random(rng, 6, p.pitch_sigma_deg, p.pitch_period_min_s, p.pitch_period_max_s);
  heave_ = Sinusoids::random(rng, 5, p.heave_sigma_m, p.heave_period_min_s, p.heave_period_max_s);
  yaw_ = Sinusoids::random(rng, 3, p.yaw_sigma_deg, p.yaw_period_min_s, p.yaw_period_max_s);
  // Current: gusty magnitude and a slowly veering direction (periods of tens of s).
  current_speed_ = Sinusoids::random(rng, 3, 0.18 * p.current_mean_mps, 25.0, 90.0);
  current_dir_ = Sinusoids::random(rng, 2, 0.25, 40.0, 120.0);
  // Ship wakes: a Poisson process (exponential gaps, at least 6 s), the first within
  // the first 8 s in every sea state so short missions see one too.
  double t = rng.uniform(2.0, 8.0);
  while (t < duration_s + 10.0) {
    Wake w;
    w.t0_s = t;
    w.amplitude_deg = rng.uniform(p.wake_amp_min_deg, p.wake_amp_max_deg);
    w.period_s = rng.uniform(1.4, 2.4);
    w.decay_s = rng.uniform(2.0, 4.0);
    w.direction_rad = rng.uniform(0, 2.0 * M_PI);
    w.heave_m = rng.uniform(p.wake_heave_min_m, p.wake_heave_max_m);
    w.push_mps = rng.uniform(p.wake_push_min_mps, p.wake_push_max_mps);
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
    wakes.push_back({{"t0_s", w.t0_s},
                     {"amplitude_deg", w.amplitude_deg},
                     {"period_s", w.period_s},
                     {"decay_s", w.decay_s},
                     {"direction_deg", w.direction_rad * 180.0 / M_PI},
                     {"heave_m", w.heave_m}});
  return {{"current_mean_mps", p_.current_mean_mps},
          {"current_direction_deg", current_dir_rad_ * 180.0 / M_PI},
          {"roll_sigma_deg", p_.roll_sigma_deg},
          {"pitch_sigma_deg", p_.pitch_sigma_deg},
          {"heave_sigma_m", p_.heave_sigma_m},
          {"tide_offset_start_m", tide0_m_},
          {"tide_rate_m_per_h", p_.tide_rate_m_per_h},
          {"wakes", wakes}};
}

namespace {

// The three named sea states, mildest first; docs/sim.md has the table and the reasons
// for each range. Wave response sigmas and periods are the kayak's (a 3 m hull on
// outrigger pontoons follows the surface: heave sigma ~ a quarter of the significant
// wave height). Fields not named keep SeaParams' defaults (tide: the same in every state).
std::vector<SeaStateProfile> makeProfiles() {
  SeaStateProfile calm{.name = "calm",
                       .current_mean_min_mps = 0.1,
                       .current_mean_max_mps = 0.5,
                       .sea = {.roll_sigma_deg = 1.0,
                               .roll_period_min_s = 1.5,
                               .roll_period_max_s = 4.5,
                               .pitch_sigma_deg = 0.7,
                               .pitch_period_min_s = 1.4,
                               .pitch_period_max_s = 4.0,
                               .heave_sigma_m = 0.04,
                               .heave_period_min_s = 2.0,
                               .heave_period_max_s = 5.0,
                               .yaw_sigma_deg = 0.5,
                               .yaw_period_min_s = 2.5,
                               .yaw_period_max_s = 7.0,
                               .wake_rate_per_min = 0.5,
                               .wake_amp_min_deg = 3,
                               .wake_amp_max_deg = 8,
                               .wake_heave_min_m = 0.05,
                               .wake_heave_max_m = 0.12,
                               .wake_push_min_mps = 0.1,
                               .wake_push_max_mps = 0.3},
                       .max_turn_rate_deg_s = 20,
                       .speed_factor = 1.0};
  SeaStateProfile moderate{.name = "moderate",
                           .current_mean_min_mps = 0.5,
                           .current_mean_max_mps = 1.2,
                           .sea = {.roll_sigma_deg = 2.0,
                                   .roll_period_min_s = 1.8,
                                   .roll_period_max_s = 5.0,
                                   .pitch_sigma_deg = 1.5,
                                   .pitch_period_min_s = 1.6,
                                   .pitch_period_max_s = 4.5,
                                   .heave_sigma_m = 0.08,
                                   .heave_period_min_s = 2.2,
                                   .heave_period_max_s = 6.0,
                                   .yaw_sigma_deg = 1.0,
                                   .yaw_period_min_s = 2.8,
                                   .yaw_period_max_s = 8.0,
                                   .wake_rate_per_min = 1.0,
                                   .wake_amp_min_deg = 6,
                                   .wake_amp_max_deg = 12,
                                   .wake_heave_min_m = 0.10,
                                   .wake_heave_max_m = 0.22,
                                   .wake_push_min_mps = 0.2,
                                   .wake_push_max_mps = 0.5},
                           .max_turn_rate_deg_s = 28,
                           .speed_factor = 1.0};
  // The seed paper's conditions: SeaParams' defaults.
  SeaStateProfile rough{.name = "rough",
                        .current_mean_min_mps = 1.0,
                        .current_mean_max_mps = 2.0,
                        .sea = {},
                        .max_turn_rate_deg_s = 35,
                        .speed_factor = 1.0};
  std::vector<SeaStateProfile> all{calm, moderate, rough};
  // Until a mission draws it, the mean current is mid-range (rough: the default 1.5 m/s).
  for (auto& p : all)
    p.sea.current_mean_mps = 0.5 * (p.current_mean_min_mps + p.current_mean_max_mps);
  return all;
}

const std::vector<SeaStateProfile>& profiles() {
  static const std::vector<SeaStateProfile> all = makeProfiles();
  return all;
}

}  // namespace

const std::vector<std::string>& seaStateNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& p : profiles()) n.push_back(p.name);
    return n;
  }();
  return names;
}

const SeaStateProfile& seaStateProfile(const std::string& name) {
  for (const auto& p : profiles())
    if (p.name == name) return p;
  std::string allowed;  // "calm, moderate or rough"
  const auto& names = seaStateNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    allowed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  throw UsageError("unknown sea state '" + name + "' (expected " + allowed + ")");
}

nlohmann::json SeaStateProfile::toJson() const {
  const auto range = [](double lo, double hi) { return nlohmann::json::array({lo, hi}); };
  return {{"name", name},
          {"current_mean_range_mps", range(current_mean_min_mps, current_mean_max_mps)},
          {"roll_sigma_deg", sea.roll_sigma_deg},
          {"roll_period_range_s", range(sea.roll_period_min_s, sea.roll_period_max_s)},
          {"pitch_sigma_deg", sea.pitch_sigma_deg},
          {"pitch_period_range_s", range(sea.pitch_period_min_s, sea.pitch_period_max_s)},
          {"heave_sigma_m", sea.heave_sigma_m},
          {"heave_period_range_s", range(sea.heave_period_min_s, sea.heave_period_max_s)},
          {"yaw_sigma_deg", sea.yaw_sigma_deg},
          {"yaw_period_range_s", range(sea.yaw_period_min_s, sea.yaw_period_max_s)},
          {"wake_rate_per_min", sea.wake_rate_per_min},
          {"wake_amplitude_range_deg", range(sea.wake_amp_min_deg, sea.wake_amp_max_deg)},
          {"wake_heave_range_m", range(sea.wake_heave_min_m, sea.wake_heave_max_m)},
          {"wake_push_range_mps", range(sea.wake_push_min_mps, sea.wake_push_max_mps)},
          {"max_turn_rate_deg_s", max_turn_rate_deg_s},
          {"speed_factor", speed_factor}};
}

}  // namespace wl::sim
