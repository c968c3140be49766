#pragma once
// The truth/ folder of a simulated mission: trajectories (TUM), the structure mesh
// (PLY with face `submerged`) and truth.json (scene parameters, characteristic
// lengths, true extrinsics, sea state, sonar clock). Contents are deterministic: no
// timings or host details go in.
#include <filesystem>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/sim/lidar_model.hpp"
#include "core/sim/scene.hpp"
#include "core/sim/sea_state.hpp"
#include "core/sim/simulator.hpp"
#include "core/sim/sonar_model.hpp"

namespace wl::sim {

struct MissionTruth {
  Trajectory lidar;            // T_structure_lidar at each scan time
  Trajectory sonar;            // T_structure_sonar at each ping time
  Trajectory structure_world;  // T_world_structure at each scan time
  Trajectory vehicle_world;    // T_world_vehicle at each scan time
  std::vector<std::size_t> points_per_scan;
  std::size_t sonar_structure_hits = 0, sonar_seabed_hits = 0;
};

void writeTruth(const std::filesystem::path& out, const SimOptions& o, const Scene& scene,
                const SeaState& sea, const Rig& rig, const LidarSpec& lidar,
                const SonarModel& sonar, double sonar_first_ping_s, double sonar_rate_ppm,
                const SimSummary& summary, const MissionTruth& truth);

}  // namespace wl::sim
