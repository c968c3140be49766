#pragma once
// A simulated mission for a test: the simulator's defaults (rough sea) with the sonar off,
// written to a fresh scratch folder. Tests that need other options build SimOptions
// themselves.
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

}  // namespace wl::test
