#pragma once
// simulateMission: the whole synthetic mission (scene, sea, vehicle, LiDAR, sonar)
// written as a mission directory with ground truth (docs/contract.md, docs/formats.md,
// docs/sim.md). Deterministic for a seed: the same options give byte-identical files.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/common/progress.hpp"
#include "core/geometry/pose.hpp"
#include "core/sim/lidar_model.hpp"
#include "core/sim/sea_state.hpp"
#include "core/sim/sonar_model.hpp"

namespace wl::sim {

struct SimOptions {
  std::string scene = "jetty";
  std::string sea = kDefaultSeaState;  // calm, moderate or rough (seaStateProfile)
  double duration_s = 60;
  std::uint64_t seed = 1;
  bool sonar = true;
  double lidar_rate_hz = 10;
  int azimuth_steps = 4000;  // per revolution; fewer for quick tests
  double sonar_rate_hz = 15;
  std::filesystem::path out;
};

// Sensor mounts on the vehicle (vehicle frame: x forward, y port, z up, origin on the
// waterline at the kayak's centre).
struct Rig {
  Pose T_vehicle_lidar;  // 1.1 m up, mounted upside down (roll 180 degrees)
  Pose T_vehicle_sonar;  // below the hull, fan to starboard, tilted 20 degrees down
  Pose sonarToLidar() const { return T_vehicle_lidar.inverse() * T_vehicle_sonar; }
  static Rig standard();
};

struct SimSummary {
  std::size_t scans = 0, pings = 0;
  std::uint64_t lidar_rays = 0, sonar_rays = 0;
  double lidar_seconds = 0, wall_seconds = 0;
  double rays_per_second = 0;  // LiDAR rays over the ray-casting wall time
  std::size_t points_min = 0, points_median = 0, points_max = 0;
  std::size_t empty_scans = 0;  // "nearly empty": fewer returns than emptyThreshold()
  std::size_t spurious_points = 0;
  // truth/observed.ply: points kept (one per 5 cm cube) and the time spent thinning the
  // exact hits and writing the file (part of wall_seconds).
  std::size_t observed_points = 0;
  double observed_seconds = 0;
  double path_length_m = 0, max_cross_track_m = 0, max_roll_deg = 0, max_tilt_deg = 0;
  std::string sea_state;        // the profile's name
  double current_mean_mps = 0;  // drawn from the profile's range
  std::size_t wakes = 0;        // ship wakes arriving during the mission
  // A scan is nearly empty when fewer than 0.5 % of its rays return (1280 points for
  // 64 x 4000 rays), e.g. when a wake tilts the sensor towards the sky.
  static std::size_t emptyThreshold(std::size_t rays_per_scan) { return rays_per_scan / 200; }
};

// Throws UsageError for bad options (unknown scene or sea state, non-positive duration
// or rate, output folder not empty and not a previous mission), CancelledError when
// cancelled.
SimSummary simulateMission(const SimOptions& options, Progress& progress);

}  // namespace wl::sim
