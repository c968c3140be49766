#pragma once
// A small simulated mission with sonar for the project tests: 2 s of the jetty, calm sea,
// 1000 LiDAR azimuth steps (a few seconds to simulate; its mission.json carries sonar
// extrinsics, so a new project records them as "mission").
#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/progress.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/test_support.hpp"

namespace wl::test {

inline std::filesystem::path smallSonarMission(const std::string& scratch, double duration_s = 2) {
  sim::SimOptions o;
  o.scene = "jetty";
  o.duration_s = duration_s;
  o.seed = 3;
  o.sea = "calm";
  o.azimuth_steps = 1000;
  o.out = scratchDir(scratch) / "mission";
  sim::simulateMission(o, Progress::null());
  return o.out;
}

inline void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace wl::test
