#pragma once
// A synthetic set of pings with known echoes, shaped like the simulator's side-looking
// sonar (core/sim/sonar_model.cpp): a vertical fan under the surface, tilted 15 degrees
// down, a wall at a distance that drifts from ping to ping and is absent in some pings
// (gaps between piles), the sea bed below, one ray per beam, incidence-weighted echoes
// lasting the pulse length, side lobes over 24 beams (not echoes: detections there are
// false alarms). No surface ghosts, shadows or gain error: the simulated missions have
// those.
#include <cstdint>
#include <vector>

#include "core/sonar/echo_truth.hpp"
#include "core/sonar/ping.hpp"
#include "core/sonar/synthetic_ping.hpp"

namespace wl::bench {

struct SyntheticSet {
  sonar::Ping background;
  std::vector<sonar::Ping> pings;
  sonar::EchoTruth truth;
};

// The simulator's sonar as synthetic_ping renders it, side lobes on.
sonar::SyntheticSonar simulatorLikeSonar();
SyntheticSet makeSyntheticSet(int pings, std::uint64_t seed,
                              const sonar::SyntheticSonar& s = simulatorLikeSonar());

}  // namespace wl::bench
