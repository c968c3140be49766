#include "core/sonar/synthetic_ping.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace wl::sonar {

namespace {
double uniform(std::mt19937_64& g) {  // in (0, 1]
  return (static_cast<double>(g() >> 11) + 1.0) * 0x1.0p-53;
}
double rayleighUnitMean(std::mt19937_64& g) {
  return std::sqrt(-2.0 * std::log(uniform(g))) / 1.2533141373155;
}
}  // namespace

double syntheticNoiseScale(const SyntheticSonar& s, int bin, int beam) {
  const double range = s.range_min_m + (bin + 0.5) * (s.range_max_m - s.range_min_m) / s.bins;
  const double angle = -s.fan_deg / 2 + (beam + 0.5) * s.fan_deg / s.beams;
  const double edge = std::abs(angle) / (s.fan_deg / 2);
  const double ringdown = 36.0 * std::exp(-(range - s.range_min_m) / 0.5);
  const double gain = 10.0 * std::pow(range / s.range_max_m, 2);
  return s.noise_gain * (12.0 + ringdown + gain + 7.0 * std::pow(edge, 3));
}

Ping syntheticGeometry(const SyntheticSonar& s) {
  Ping p;
  p.bins = s.bins;
  p.beams = s.beams;
  p.bit_depth = s.bit_depth;
  p.range_start_m = s.range_min_m;
  p.bin_size_m = (s.range_max_m - s.range_min_m) / std::max(s.bins, 1);
  p.bearing_rad.resize(static_cast<std::size_t>(std::max(s.beams, 0)));
  for (int b = 0; b < s.beams; ++b)
    p.bearing_rad[b] = (-s.fan_deg / 2 + (b + 0.5) * s.fan_deg / s.beams) * M_PI / 180;
  p.intensity.assign(static_cast<std::size_t>(std::max(s.bins, 0)) * std::max(s.beams, 0), 0);
  p.source = "synthetic";
  return p;
}

Ping syntheticPing(const SyntheticSonar& s, std::span<const SyntheticEcho> echoes,
                   std::uint64_t seed) {
  Ping p = syntheticGeometry(s);
  std::mt19937_64 g(seed);
  // Echo energy (amplitude squared) per cell: the covered part of each bin, times the
  // beam pattern across beams.
  std::vector<double> e2(p.intensity.size(), 0.0);
  const int K = std::max(0, s.sidelobe_beams);
  const double first = std::pow(10.0, s.sidelobe_db / 10);
  for (const SyntheticEcho& e : echoes) {
    const double a = e.bin + 0.5, z = a + std::max(s.pulse_bins, 1e-3);  // edge coordinates
    for (int r = std::max(0, static_cast<int>(a)); r < std::min(s.bins, static_cast<int>(z) + 1);
         ++r) {
      const double cover = std::min<double>(z, r + 1) - std::max<double>(a, r);
      if (cover <= 0) continue;
      for (int k = -K; k <= K; ++k) {
        const int b = e.beam + k;
        if (b < 0 || b >= s.beams) continue;
        const double w = k == 0 ? 1.0 : first / std::abs(k);
        e2[p.index(r, b)] += e.amplitude * e.amplitude * cover * w;
      }
    }
  }
  const double top = p.maxValue();
  for (int r = 0; r < s.bins; ++r)
    for (int b = 0; b < s.beams; ++b) {
      const std::size_t i = p.index(r, b);
      const double noise = syntheticNoiseScale(s, r, b) * std::sqrt(-2.0 * std::log(uniform(g)));
      const double amp = std::sqrt(e2[i]) * (s.speckle ? rayleighUnitMean(g) : 1.0);
      const double v = std::sqrt(noise * noise + amp * amp) * s.level_scale;
      p.intensity[i] = static_cast<std::uint16_t>(std::clamp(std::round(v), 0.0, top));
    }
  return p;
}

}  // namespace wl::sonar
