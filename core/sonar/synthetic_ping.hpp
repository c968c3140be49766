#pragma once
// Synthetic pings with echoes at known bins, for the detector tests and the synthetic
// set of bench/sonar (docs/sonar.md "Detection"): the noise floor of the simulator's
// sonar (core/sim/sonar_model.cpp: near-field ring-down, gain rising with range, noisier
// fan edges, Rayleigh speckle) and echoes as it renders them: from its leading edge an
// echo lasts the pulse length (each bin gets the part of the bin the pulse covers), the
// beam pattern's side lobes spread it over neighbouring beams (power 10^(dB/10) / k at k
// beams away), and the total echo amplitude of a cell is speckled.
#include <cstdint>
#include <span>

#include "core/sonar/ping.hpp"

namespace wl::sonar {

struct SyntheticSonar {
  int bins = 380, beams = 256;
  double fan_deg = 45, range_min_m = 0.5, range_max_m = 10;
  int bit_depth = 8;
  double level_scale = 1;   // intensity units per 8-bit level (e.g. 256 for a 16-bit ping)
  double noise_gain = 1;    // multiplies the noise floor
  double pulse_bins = 3.2;  // the simulator's 0.08 m pulse in 2.5 cm bins
  double sidelobe_db = -15;
  int sidelobe_beams = 0;  // 0: no side lobes (the simulator's: 24)
  bool speckle = true;     // Rayleigh fading of the echoes (false: their mean amplitude)
};

struct SyntheticEcho {
  int beam = 0;
  double bin = 0;          // the bin (centre coordinates) of its leading edge: the truth
  double amplitude = 150;  // mean amplitude of a bin the pulse covers fully, 8-bit levels
};

// Rayleigh scale (the most frequent value) of the noise floor, in 8-bit levels.
double syntheticNoiseScale(const SyntheticSonar& s, int bin, int beam);
// The sonar's geometry with all-zero intensity.
Ping syntheticGeometry(const SyntheticSonar& s);
// Noise floor plus echoes; seed keys the speckle (same seed, same ping).
Ping syntheticPing(const SyntheticSonar& s, std::span<const SyntheticEcho> echoes,
                   std::uint64_t seed);

}  // namespace wl::sonar
