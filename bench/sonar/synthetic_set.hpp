#pragma once
// A synthetic set of pings with known echoes, shaped like the simulator's side-looking
// sonar (core/sim/sonar_model.cpp): a vertical fan under the surface, tilted 15 degrees
// down, a wall at a
// distance that drifts from ping to ping and is absent in some pings (gaps between
// piles), the sea bed below, incidence-weighted speckled echoes and side-lobe leakage to
// the two neighbouring beams on each side (not echoes: detections there are false
// alarms).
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

SyntheticSet makeSyntheticSet(int pings, std::uint64_t seed, const sonar::SyntheticSonar& s = {});

}  // namespace wl::bench
