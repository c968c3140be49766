#pragma once
// The mission's own sonar pings (8-bit binary PGM, rows = range bins, columns = beams;
// docs/formats.md "Sonar pings (PGM)") in the ping model (docs/sonar.md "Readers"). The
// geometry comes from mission.json's `sonar` block, defined as the simulator defines it
// (core/sim/sonar_model.hpp): beam b at -fan/2 + (b + 0.5) fan / beams, bin r centred at
// range_min + (r + 0.5) (range_max - range_min) / bins, the sound speed of
// sonar.sound_speed_mps (1500 m/s, the simulated sonar's, when not given).
#include <cstddef>
#include <filesystem>
#include <vector>

#include "core/io/mission.hpp"
#include "core/io/sonar_ping.hpp"
#include "core/sonar/ping.hpp"

namespace wl::sonar {

// Bearings (radians, ascending) of `beams` beams spread uniformly over `fan_deg`.
std::vector<double> uniformBearingsRad(int beams, double fan_deg);

// One PGM ping of a mission with the spec's geometry, time t. The image must have
// spec.beams columns and, when spec.range_bins is non-zero, that many rows (0: the rows
// are the bins); otherwise InputError naming `file`.
Ping missionPing(const SonarSpec& spec, const SonarPing& pgm, double t,
                 const std::filesystem::path& file);
Ping readMissionPing(const SonarSpec& spec, const std::filesystem::path& pgm_file, double t);

// Ping i of m.sonar->pings (file relative to m.root, its time). UsageError when the
// mission has no sonar or i is out of range.
Ping readMissionPing(const Mission& m, std::size_t i);

// The mission's background ping (an empty-scene ping, t = 0). InputError naming
// mission.json when the mission lists none.
Ping readMissionBackground(const Mission& m);

}  // namespace wl::sonar
