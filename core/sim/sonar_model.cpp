#include "core/sim/sonar_model.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/sim/rng.hpp"

namespace wl::sim {

namespace {
constexpr std::uint64_t kSonarStream = 1ULL << 40;
constexpr std::uint64_t kBackgroundPing = 0xFFFFFFFFULL;

// Noise floor plus echo amplitude, with Rayleigh speckle on both (fully developed
// speckle: amplitude = scale * sqrt(-2 ln u)), quantised to 8 bits.
SonarPing render(const SonarModel& m, const std::vector<float>& echo, std::uint64_t seed,
                 std::uint64_t ping) {
  SonarPing p;
  p.bins = m.range_bins;
  p.beams = m.beams;
  p.intensity.resize(static_cast<std::size_t>(p.bins) * p.beams);
  const std::uint64_t stream = kSonarStream + 2 * ping;
  for (int r = 0; r < p.bins; ++r)
    for (int b = 0; b < p.beams; ++b) {
      const std::size_t i = static_cast<std::size_t>(r) * p.beams + b;
      const double u1 = 1.0 - counterUniform(seed, stream, i);
      const double noise = m.noiseScale(m.binRange(r), b) * std::sqrt(-2.0 * std::log(u1));
      double value = noise;
      if (!echo.empty() && echo[i] > 0) {
        const double u2 = 1.0 - counterUniform(seed, stream + 1, i);
        // Echo amplitude: 230 for a full beam at normal incidence; speckle with mean 1.
        const double amp =
            230.0 * std::sqrt(std::min(1.5f, echo[i])) * std::sqrt(-2.0 * std::log(u2)) / 1.2533;
        value = std::sqrt(noise * noise + amp * amp);
      }
      p.intensity[i] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  return p;
}
}  // namespace

double SonarModel::noiseScale(double range_m, int beam) const {
  const double edge = std::abs(beamAngleDeg(beam)) / (fan_deg / 2);
  const double ringdown = 36.0 * std::exp(-(range_m - range_min_m) / 0.5);
  const double gain = 10.0 * std::pow(range_m / range_max_m, 2);  // time-varied gain
  return 12.0 + ringdown + gain + 7.0 * std::pow(edge, 3);
}

SonarPing sonarBackground(const SonarModel& m, std::uint64_t seed) {
  return render(m, {}, seed, kBackgroundPing);
}

SonarPing simulateSonarPing(const SonarModel& m, const SonarTargets& tg, std::uint64_t seed,
                            std::uint64_t ping_index, SonarPingStats* stats,
                            std::vector<Eigen::Vector3f>* structure_hits) {
  if (structure_hits) structure_hits->clear();
  std::vector<float> energy(static_cast<std::size_t>(m.range_bins) * m.beams, 0.0f);
  const double bin_m = (m.range_max_m - m.range_min_m) / m.range_bins;
  const double spacing_deg = m.fan_deg / m.beams;
  const int rays_per_beam = m.rays_across * m.rays_along;
  const Eigen::Matrix3d Rs = tg.T_structure_sonar.linear(), Rw = tg.T_world_sonar.linear();
  const Eigen::Vector3d os = tg.T_structure_sonar.translation();
  const Eigen::Vector3d ow = tg.T_world_sonar.translation();
  SonarPingStats st;
  for (int b = 0; b < m.beams; ++b)
    for (int ia = 0; ia < m.rays_along; ++ia)
      for (int ic = 0; ic < m.rays_across; ++ic) {
        // Eqs. (2)-(4) of the seed paper: the fan lies in the sonar x-z plane, beam angle
        // phi from x toward z; the beam's width spreads across the fan (sonar y).
        const double phi =
            (m.beamAngleDeg(b) + spacing_deg * ((ia + 0.5) / m.rays_along - 0.5)) * M_PI / 180;
        const double psi = m.beam_width_deg * ((ic + 0.5) / m.rays_across - 0.5) * M_PI / 180;
        const Eigen::Vector3d d(std::cos(phi) * std::cos(psi), std::sin(psi),
                                std::sin(phi) * std::cos(psi));
        const Eigen::Vector3d dw = Rw * d;
        double t_max = m.range_max_m;
        if (dw.z() > 0) t_max = std::min(t_max, (tg.water_level_m - ow.z()) / dw.z());
        ++st.rays;
        if (t_max <= m.range_min_m) continue;  // the surface is not a target
        RayHit best;
        float strength = 0;
        Eigen::Vector3f ds_f = Eigen::Vector3f::Zero();
        if (tg.structure) {
          const Eigen::Vector3d ds = Rs * d;
          ds_f = ds.cast<float>();
          best = tg.structure->castOne(os.cast<float>(), ds_f, static_cast<float>(t_max));
          if (best.hit()) {
            best.normal = (Rs.transpose() * best.normal.cast<double>()).cast<float>();
            strength = 1.0f;
          }
        }
        if (tg.seabed) {
          const RayHit h =
              tg.seabed->castOne(ow.cast<float>(), dw.cast<float>(), static_cast<float>(t_max));
          if (h.hit() && (!best.hit() || h.t < best.t)) {
            best = h;
            best.normal = (Rw.transpose() * h.normal.cast<double>()).cast<float>();
            strength = 0.45f;  // sand and silt reflect less than concrete and steel
          }
        }
        if (!best.hit() || best.t < m.range_min_m) continue;
        (strength == 1.0f ? st.structure_hits : st.seabed_hits)++;
        if (structure_hits && strength == 1.0f)
          structure_hits->push_back(os.cast<float>() + best.t * ds_f);
        const double cos_inc = std::abs(best.normal.cast<double>().dot(d));
        const float e = strength * static_cast<float>(0.2 + 0.8 * cos_inc) / rays_per_beam;
        // Pulse spread over neighbouring bins, and side-lobe leakage to nearby beams.
        const double fbin = (best.t - m.range_min_m) / bin_m - 0.5;
        const int r0 = static_cast<int>(std::lround(fbin));
        for (int dr = -1; dr <= 1; ++dr)
          for (int db = -2; db <= 2; ++db) {
            const int r = r0 + dr, bb = b + db;
            if (r < 0 || r >= m.range_bins || bb < 0 || bb >= m.beams) continue;
            const float wr = dr == 0 ? 0.6f : 0.2f;
            const float wb = db == 0 ? 1.0f : (std::abs(db) == 1 ? 0.06f : 0.02f);
            energy[static_cast<std::size_t>(r) * m.beams + bb] += e * wr * wb / 0.6f;
          }
      }
  if (stats) *stats = st;
  return render(m, energy, seed, ping_index);
}

}  // namespace wl::sim
