#include "core/sim/sonar_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

namespace {

// The first target along a world-frame ray: the structure (strength 1) or the sea bed
// (0.45: sand and silt reflect less than concrete and steel), with the cosine of the
// incidence angle and, for the structure, the hit point in the structure frame.
struct FirstHit {
  float t = -1, strength = 0;
  double cos_inc = 0;
  bool structure = false;
  Eigen::Vector3f point_s = Eigen::Vector3f::Zero();
};

FirstHit castFirst(const SonarTargets& tg, const Pose& T_structure_world, const Eigen::Vector3d& o,
                   const Eigen::Vector3d& dir, double t_max) {
  FirstHit f;
  if (t_max <= 0) return f;
  if (tg.structure) {
    const Eigen::Vector3f os = (T_structure_world * o).cast<float>();
    const Eigen::Vector3f ds = (T_structure_world.linear() * dir).cast<float>();
    const RayHit h = tg.structure->castOne(os, ds, static_cast<float>(t_max));
    if (h.hit()) {
      f.t = h.t;
      f.strength = 1.0f;
      f.structure = true;
      f.point_s = os + h.t * ds;
      f.cos_inc = std::abs(h.normal.cast<double>().dot(ds.cast<double>()));
    }
  }
  if (tg.seabed) {
    const RayHit h =
        tg.seabed->castOne(o.cast<float>(), dir.cast<float>(), static_cast<float>(t_max));
    if (h.hit() && (f.t < 0 || h.t < f.t)) {
      f = FirstHit{};
      f.t = h.t;
      f.strength = 0.45f;
      f.cos_inc = std::abs(h.normal.cast<double>().dot(dir));
    }
  }
  return f;
}

// Adds one echo to the energy image: from its leading edge at range_m it lasts the pulse
// length (each bin gets the fraction of the bin the pulse covers), and the beam
// pattern's side lobes spread it over neighbouring beams (power 10^(sidelobe_db/10) / k
// at k beams away).
void depositEcho(const SonarModel& m, const std::vector<float>& pattern, int beam, double range_m,
                 float energy, std::vector<float>& image) {
  const double bin_m = (m.range_max_m - m.range_min_m) / m.range_bins;
  const double a = (range_m - m.range_min_m) / bin_m;
  const double b = a + std::max(m.pulse_length_m, 1e-3) / bin_m;
  const int k_max = static_cast<int>(pattern.size()) - 1;
  for (int r = std::max(0, static_cast<int>(a));
       r < std::min(m.range_bins, static_cast<int>(b) + 1); ++r) {
    const double cover = std::min<double>(b, r + 1) - std::max<double>(a, r);
    if (cover <= 0) continue;
    const float e = energy * static_cast<float>(cover);
    float* row = image.data() + static_cast<std::size_t>(r) * m.beams;
    for (int k = -k_max; k <= k_max; ++k) {
      const int bb = beam + k;
      if (bb >= 0 && bb < m.beams) row[bb] += e * pattern[static_cast<std::size_t>(std::abs(k))];
    }
  }
}

std::vector<float> beamPattern(const SonarModel& m) {
  std::vector<float> w(static_cast<std::size_t>(std::max(0, m.sidelobe_beams)) + 1, 1.0f);
  const double first = std::pow(10.0, m.sidelobe_db / 10);
  for (std::size_t k = 1; k < w.size(); ++k) w[k] = static_cast<float>(first / k);
  return w;
}

}  // namespace

SonarPing simulateSonarPing(const SonarModel& m, const SonarTargets& tg, std::uint64_t seed,
                            std::uint64_t ping_index, SonarPingStats* stats,
                            std::vector<Eigen::Vector3f>* structure_hits,
                            SonarBeamTruth* beam_truth) {
  if (structure_hits) structure_hits->clear();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (beam_truth) {
    beam_truth->structure_m.assign(static_cast<std::size_t>(m.beams), nan);
    beam_truth->seabed_m.assign(static_cast<std::size_t>(m.beams), nan);
  }
  std::vector<float> energy(static_cast<std::size_t>(m.range_bins) * m.beams, 0.0f);
  const std::vector<float> pattern = beamPattern(m);
  const double spacing_deg = m.fan_deg / m.beams;
  const float per_ray = 1.0f / static_cast<float>(m.rays_across * m.rays_along);
  const Pose T_sw = tg.T_structure_sonar * tg.T_world_sonar.inverse();
  const Eigen::Matrix3d Rw = tg.T_world_sonar.linear();
  const Eigen::Vector3d ow = tg.T_world_sonar.translation();
  const auto gain = [&](double r) {
    return static_cast<float>(std::pow(10.0, m.gain_error_db_per_m * (r - 5.0) / 10));
  };
  SonarPingStats st;
  for (int b = 0; b < m.beams; ++b)
    for (int ia = 0; ia < m.rays_along; ++ia)
      for (int ic = 0; ic < m.rays_across; ++ic) {
        // Eqs. (2)-(4) of the seed paper: the fan lies in the sonar x-z plane, beam angle
        // phi from x toward z; the beam's width spreads across the fan (sonar y).
        const double phi =
            (m.beamAngleDeg(b) + spacing_deg * ((ia + 0.5) / m.rays_along - 0.5)) * M_PI / 180;
        const double psi = m.beam_width_deg * ((ic + 0.5) / m.rays_across - 0.5) * M_PI / 180;
        const Eigen::Vector3d dw =
            Rw * Eigen::Vector3d(std::cos(phi) * std::cos(psi), std::sin(psi),
                                 std::sin(phi) * std::cos(psi));
        ++st.rays;
        const double t_surface = dw.z() > 0 ? (tg.water_level_m - ow.z()) / dw.z()
                                            : std::numeric_limits<double>::infinity();
        const FirstHit h = castFirst(tg, T_sw, ow, dw, std::min(m.range_max_m, t_surface));
        if (h.t >= m.range_min_m) {
          (h.structure ? st.structure_hits : st.seabed_hits)++;
          if (structure_hits && h.structure) structure_hits->push_back(h.point_s);
          if (beam_truth) {
            float& truth = (h.structure ? beam_truth->structure_m : beam_truth->seabed_m)[b];
            if (std::isnan(truth) || h.t < truth) truth = h.t;
          }
          const float e = h.strength * static_cast<float>(0.2 + 0.8 * h.cos_inc) * per_ray;
          depositEcho(m, pattern, b, h.t, e * gain(h.t), energy);
          continue;
        }
        // Multipath: the ray reaches the water surface, bounces and finds the structure;
        // the echo returns the same way and shows at the path's length (a ghost).
        if (h.t >= 0 || !(t_surface < m.range_max_m) || m.surface_reflection <= 0) continue;
        const Eigen::Vector3d down(dw.x(), dw.y(), -dw.z());
        const Eigen::Vector3d p = ow + t_surface * dw + 1e-4 * down;
        const FirstHit g = castFirst(tg, T_sw, p, down, m.range_max_m - t_surface);
        if (!g.structure) continue;
        ++st.ghost_hits;
        const double range = t_surface + g.t;
        const float e =
            static_cast<float>(m.surface_reflection * (0.2 + 0.8 * g.cos_inc)) * per_ray;
        depositEcho(m, pattern, b, range, e * gain(range), energy);
      }
  if (stats) *stats = st;
  return render(m, energy, seed, ping_index);
}

}  // namespace wl::sim
