#pragma once
// Simulated missions for tests, each written to a fresh scratch folder:
//  - simulatedMission: the simulator's defaults (rough sea) with the sonar off;
//  - sonarJettyMission: the short jetty with the sonar that the sonar-half tests share.
// Tests that need other options build SimOptions themselves.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/common/progress.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/test_support.hpp"

namespace wl::test {

inline std::filesystem::path simulatedMission(const std::string& scene, double duration_s,
                                              std::uint64_t seed, const std::string& scratch,
                                              int azimuth_steps = sim::SimOptions{}.azimuth_steps) {
  sim::SimOptions o;
  o.scene = scene;
  o.duration_s = duration_s;
  o.seed = seed;
  o.sonar = false;
  o.azimuth_steps = azimuth_steps;
  o.out = scratchDir(scratch);
  sim::simulateMission(o, Progress::null());
  return o.out;
}

// The 12 s jetty with the sonar on, calm sea (the sonar's view stays on the piles), seed 5,
// 1000 LiDAR azimuth steps: enough pings and piles for the combined model and the
// extrinsic calibration to have something to fit, in a few seconds of simulation.
inline std::filesystem::path sonarJettyMission(const std::string& scratch) {
  sim::SimOptions o;
  o.scene = "jetty";
  o.duration_s = 12;
  o.seed = 5;
  o.sea = "calm";
  o.azimuth_steps = 1000;
  o.out = scratchDir(scratch);
  sim::simulateMission(o, Progress::null());
  return o.out;
}

}  // namespace wl::test
