#pragma once
// The mission directory (docs/contract.md; schema in docs/formats.md): mission.json, lidar/,
// sonar/, optionally truth/.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/pose.hpp"

namespace wl {

struct MissionScan {
  std::filesystem::path file;  // relative to the mission root
  double t = 0;                // seconds
};
struct MissionPing {
  std::filesystem::path file;  // relative to the mission root
  double t = 0;
};

struct SonarSpec {
  std::string model;
  int beams = 256;
  double fan_deg = 45, beam_width_deg = 1, range_min_m = 0.5, range_max_m = 10;
  int range_bins = 0;
  double sound_speed_mps = 1500;  // the speed of sound the sonar assumed for its ranges
  // The water surface seen from the sonar at rest (the vehicle floats): its up direction
  // in the sonar frame and the sonar's depth below it. depth_m < 0: not given.
  Eigen::Vector3d surface_up_in_sonar = Eigen::Vector3d::Zero();
  double depth_m = -1;
  std::filesystem::path background;  // relative to the root; may be empty
  std::vector<MissionPing> pings;
};

struct Mission {
  std::filesystem::path root;
  int format_version = 1;
  std::string name, created_by;
  std::string lidar_model;
  double lidar_rate_hz = 10;
  std::vector<MissionScan> scans;
  std::optional<SonarSpec> sonar;
  Pose sonar_to_lidar = Pose::Identity();  // Eq. (5): sonar-frame points into the LiDAR frame
  // truth/trajectory.tum exists under root.
  bool hasTruth() const;
};

inline constexpr int kMissionFormatVersion = 1;

// Validates (docs/formats.md); throws InputError naming mission.json and the key.
Mission readMission(const std::filesystem::path& dir);
// The same checks on `mission_json` as the text of dir/mission.json (the listed files are
// looked up under dir).
Mission readMission(const std::filesystem::path& dir, std::string_view mission_json);
// Writes m.root/mission.json atomically.
void writeMissionJson(const Mission& m);
nlohmann::json missionToJson(const Mission& m);

// {"translation_m": [x, y, z], "rpy_deg": [roll, pitch, yaw]}, R = Rz(yaw) Ry(pitch) Rx(roll).
nlohmann::json extrinsicsToJson(const Pose& p);
Pose extrinsicsFromJson(const nlohmann::json& j, const std::filesystem::path& file_for_errors);

}  // namespace wl
