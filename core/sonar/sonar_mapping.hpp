#pragma once
// The sonar half of the combined model (seed paper Algorithm 3; docs/sonar.md): every
// ping detected, each detection placed with the sonar pose at the ping's own time,
// detections at or beyond the water surface rejected with their reason, the beams
// inserted into the sonar's occupancy grid. The detections are also kept in the sonar
// frame (SonarDetections) so new extrinsics or a clock offset re-project them without
// detecting again (the tuning fast path, reprojection.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/common/progress.hpp"
#include "core/sonar/detection.hpp"
#include "core/sonar/geometry.hpp"
#include "core/sonar/sonar_occupancy.hpp"

namespace wl::sonar {

// Pings in time order, loaded one at a time.
struct PingSource {
  std::size_t count = 0;
  std::function<double(std::size_t)> time;  // ping time without loading it
  std::function<Ping(std::size_t)> load;    // throws InputError naming the file
};

struct SonarMappingParams {
  Pose sonar_to_lidar = Pose::Identity();  // Eq. (5)
  double sound_speed_mps = 0;              // true speed; 0: the sonar's own
  double clock_offset_s = 0;               // added to every ping time
  PingPoseRule pose_rule = PingPoseRule::Interpolate;
  double max_pose_gap_s = 2.0;  // above the default Δt (1 s) of the map scans
  WaterPlane water;
  SonarOccupancyParams occupancy;
  bool occupancy_on = true;
};

// Accepted detections in the sonar frame: ping index, bearing and corrected range.
struct SonarDetections {
  std::vector<double> ping_t;       // per ping (with the clock offset not applied)
  std::vector<std::uint32_t> ping;  // per detection
  std::vector<float> bearing_rad, range_m, strength;
};

struct SonarMappingStats {
  std::uint64_t pings_read = 0, pings_used = 0, pings_without_pose = 0, pings_empty = 0;
  std::uint64_t detections = 0, accepted = 0, rejected_above_water = 0, rejected_ghost = 0;
  std::uint64_t rejected_out_of_range = 0;
  double read_s = 0, detect_s = 0, place_s = 0, occupancy_s = 0;
};
nlohmann::json toJson(const SonarMappingStats& s);

struct SonarMappingResult {
  std::vector<Eigen::Vector3f> points;  // map frame, accepted detections
  std::vector<float> strength;
  std::vector<std::uint32_t> ping;                   // index of each point's ping
  std::vector<Eigen::Vector3f> ping_origin;          // per ping: the sonar in the map; NaN: no pose
  SonarDetections detections;                        // the same detections in the sonar frame
  Eigen::Vector3d up_map = Eigen::Vector3d::Zero();  // the water's vertical; zero: unknown
  std::unique_ptr<octomap::OcTree> tree;             // null when occupancy_on is false
  SonarMappingStats stats;
  SonarOccupancyStats occupancy;
};

// The water's up direction in the map frame: the mission's at-rest up direction (sonar
// frame) turned by every posed ping's attitude and averaged. The vehicle rolls and
// pitches about the water's vertical, so the mean is the vertical and each ping sees the
// surface tilted by its own roll and pitch (at 10 m, 10 degrees of roll is 1.7 m of
// surface height the at-rest plane would miss). Zero when the surface is unknown.
Eigen::Vector3d waterUpInMap(const std::vector<double>& ping_t, const PingPoser& poser,
                             const WaterPlane& water);

// lidar_in_map: the registered LiDAR trajectory (map frame). Progress is (ping, pings);
// throws CancelledError when cancelled.
SonarMappingResult mapSonar(const PingSource& pings, const Detector& detector,
                            const Trajectory& lidar_in_map, const SonarMappingParams& params,
                            Progress& progress = Progress::null());

}  // namespace wl::sonar
