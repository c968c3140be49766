#pragma once
// Detectors of structure echoes in one ping (docs/sonar.md "Detection"). Every detector
// answers the same question, behind one interface, so one harness scores them all: for
// each beam, at which range bins is there an echo? A detector is calibrated once on the
// mission's background ping (an empty-scene ping: noise, ring-down and gain only).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/sonar/ping.hpp"

namespace wl::sonar {

struct Detection {
  int beam = 0;
  float bin = 0;       // range bin, sub-bin refined where the detector does that
  float strength = 0;  // intensity at the detection, in the ping's own units
};

class Detector {
 public:
  virtual ~Detector() = default;
  virtual std::string name() const = 0;
  // Learns what the detector needs from the background ping (same geometry as the pings).
  virtual void calibrate(const Ping& background) = 0;
  // Detections of one ping, ordered by beam then bin.
  virtual std::vector<Detection> detect(const Ping& ping) const = 0;
};

}  // namespace wl::sonar
