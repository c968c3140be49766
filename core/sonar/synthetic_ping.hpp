#pragma once
// Synthetic pings with echoes at known bins, for the detector tests and the synthetic
// set of bench/sonar (docs/sonar.md "Detection"): the noise floor of the simulator's
// sonar (core/sim/sonar_model.cpp: near-field ring-down, gain rising with range, noisier
// fan edges, Rayleigh speckle) and echoes spread over neighbouring bins as its pulse
// spreads them (energy 0.2, 0.6, 0.2 around the echo's bin), each with its own speckle.
#include <cstdint>
#include <span>

#include "core/sonar/ping.hpp"

namespace wl::sonar {

struct SyntheticSonar {
  int bins = 380, beams = 256;
  double fan_deg = 45, range_min_m = 0.5, range_max_m = 10;
  int bit_depth = 8;
  double level_scale = 1;  // intensity units per 8-bit level (e.g. 256 for a 16-bit ping)
  double noise_gain = 1;   // multiplies the noise floor
  int tail_bins = 0;       // pulse-length spread: energy decaying over this many bins behind
};

struct SyntheticEcho {
  int beam = 0;
  double bin = 0;          // where the echo starts (the truth the harness scores against)
  double amplitude = 150;  // mean echo amplitude at its centre bin, in 8-bit levels
  bool speckle = true;     // Rayleigh fading of the echo (false: exactly `amplitude`)
};

// Rayleigh scale (the most frequent value) of the noise floor, in 8-bit levels.
double syntheticNoiseScale(const SyntheticSonar& s, int bin, int beam);
// The sonar's geometry with all-zero intensity.
Ping syntheticGeometry(const SyntheticSonar& s);
// Noise floor plus echoes; seed keys the speckle (same seed, same ping).
Ping syntheticPing(const SyntheticSonar& s, std::span<const SyntheticEcho> echoes,
                   std::uint64_t seed);

}  // namespace wl::sonar
