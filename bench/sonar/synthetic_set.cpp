#include "bench/sonar/synthetic_set.hpp"

#include <cmath>
#include <limits>

namespace wl::bench {

namespace {
constexpr double kSonarDepth = 0.8, kSeabedDepth = 3.0;  // below the surface, m
constexpr double kTiltDeg = 15;                          // fan centre below the horizontal
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The echoes of ping i and its truth row (ranges in m, NaN where none).
std::vector<sonar::SyntheticEcho> scene(const sonar::SyntheticSonar& s, int i, float* structure,
                                        float* seabed) {
  const double bin_m = (s.range_max_m - s.range_min_m) / s.bins;
  const double wall = 5.0 + 2.0 * std::sin(i / 25.0);  // horizontal distance, m
  const bool pile = (i / 40) % 3 != 2;                 // one ping in three sees no wall
  std::vector<sonar::SyntheticEcho> echoes;
  for (int b = 0; b < s.beams; ++b) {
    // Fan angle from the horizontal, up positive.
    const double a = (-s.fan_deg / 2 + (b + 0.5) * s.fan_deg / s.beams - kTiltDeg) * M_PI / 180;
    const double surface = a > 0 ? kSonarDepth / std::sin(a) : 1e9;
    const double bed = a < 0 ? (kSeabedDepth - kSonarDepth) / std::sin(-a) : 1e9;
    const double w = pile ? wall / std::cos(a) : 1e9;
    structure[b] = seabed[b] = kNaN;
    double range = 0, amp = 0;
    if (w < bed && w < surface && w < s.range_max_m) {
      range = w;
      amp = 230 * std::sqrt(0.2 + 0.8 * std::cos(a));
      structure[b] = static_cast<float>(w);
    } else if (bed < surface && bed < s.range_max_m) {
      range = bed;
      amp = 230 * std::sqrt(0.45 * (0.2 + 0.8 * std::sin(-a)));
      seabed[b] = static_cast<float>(bed);
    } else {
      continue;
    }
    const double bin = (range - s.range_min_m) / bin_m - 0.5;
    echoes.push_back({b, bin, amp});
  }
  return echoes;
}
}  // namespace

sonar::SyntheticSonar simulatorLikeSonar() {
  sonar::SyntheticSonar s;
  s.sidelobe_beams = 24;
  return s;
}

SyntheticSet makeSyntheticSet(int pings, std::uint64_t seed, const sonar::SyntheticSonar& s) {
  SyntheticSet set;
  set.background = sonar::syntheticPing(s, {}, seed * 1000003u);
  set.truth.pings = pings;
  set.truth.beams = s.beams;
  set.truth.structure_m.resize(static_cast<std::size_t>(pings) * s.beams);
  set.truth.seabed_m.resize(set.truth.structure_m.size());
  for (int i = 0; i < pings; ++i) {
    const std::size_t row = static_cast<std::size_t>(i) * s.beams;
    const auto echoes =
        scene(s, i, set.truth.structure_m.data() + row, set.truth.seabed_m.data() + row);
    set.pings.push_back(sonar::syntheticPing(s, echoes, seed * 1000003u + 1 + i));
    set.pings.back().t = i / 15.0;
  }
  return set;
}

}  // namespace wl::bench
