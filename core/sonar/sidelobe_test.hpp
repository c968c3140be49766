#pragma once
// Side-lobe rejection across beams (docs/sonar.md "Detection"). The beam pattern's side
// lobes put part of every echo's energy into the neighbouring beams at the same range
// (power 10^(first_db/10) / k at k beams away, up to `beams` away, as the simulator
// models it and as a real array's pattern falls off), so a strong echo shows as an arc
// that per-beam detectors take for echoes. An echo of beam b starting at bin r is taken
// for a side lobe when its own energy above the noise, averaged over window_bins bins
// (the pulse: speckle makes single cells unreliable), is not above margin times the
// energy its neighbours' echoes send into it through the pattern.
#include <vector>

#include "core/sonar/detector_params.hpp"
#include "core/sonar/ping.hpp"

namespace wl::sonar {

class SidelobeTest {
 public:
  explicit SidelobeTest(const SidelobeParams& p = {});
  // The noise energy (mean intensity squared) of the background around every cell.
  void calibrate(const Ping& background);
  bool enabled() const { return p_.enabled && !noise2_.empty(); }
  // True when the echo of beam b starting at bin r is explained by its neighbours' side
  // lobes. p has the background's shape.
  bool isSidelobe(const Ping& p, int b, int r) const;

 private:
  SidelobeParams p_;
  std::vector<float> gain_;    // per k = 1..beams: the pattern's power
  std::vector<float> noise2_;  // per cell: mean squared background intensity nearby
};

}  // namespace wl::sonar
