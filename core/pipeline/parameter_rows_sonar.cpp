// The parameter table's sonar rows (seed paper Sec. 4.3, Algorithm 3; docs/sonar.md); the
// table itself is parameter_table.cpp.
#include "core/pipeline/choice_names.hpp"
#include "core/pipeline/parameter_rows.hpp"
#include "core/sonar/detector_factory.hpp"
#include "core/sonar/sonar_mapping.hpp"

namespace wl::parameter_rows {

using nlohmann::json;

// Rows laid out by hand, several named fields to a line (clang-format would give each its own).
// A row leaves out the fields it does not need: GCC's -Wextra would warn for each of them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
// clang-format off
namespace {

// Sonar placement and occupancy (docs/sonar.md "Geometry", "Occupancy")
void addSonarPlacementRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const char* sonar = kStageSonar;
  const sonar::SonarMappingParams S;
  const sonar::SonarOccupancyParams O;
  t.push_back({.key = "sonar_sound_speed_mps", .label = "Speed of sound",
               .type = T::Double, .unit = "m/s",
               .default_value = S.sound_speed_mps, .min = 0.0, .max = 1700.0, .step = 1,
               .stage = sonar, .group = "Sonar",
               .help = "true speed of sound for ranges; 0 = the one the sonar assumed"});
  t.push_back({.key = "sonar_clock_offset_s", .label = "Sonar clock offset",
               .type = T::Double, .unit = "s",
               .default_value = S.clock_offset_s, .min = -5.0, .max = 5.0, .step = 0.001,
               .stage = sonar, .group = "Sonar",
               .help = "added to every ping time before its pose is looked up"});
  t.push_back({.key = "sonar_pose", .label = "Ping pose", .type = T::Choice,
               .default_value = S.pose_rule == sonar::PingPoseRule::LastScan ? "last_scan"
                                                                             : "interpolate",
               .choices = {"interpolate", "last_scan"}, .stage = sonar, .group = "Sonar",
               .help = "ping pose: SE(3) between the scans around it, or the last scan's "
                       "(Algorithm 3 line 9)"});
  t.push_back({.key = "sonar_max_pose_gap_s", .label = "Maximum pose gap",
               .type = T::Double, .unit = "s",
               .default_value = S.max_pose_gap_s, .min = 0.01, .max = 60.0, .step = 0.1,
               .stage = sonar, .group = "Sonar",
               .help = "pings between scans further apart than this get no pose (counted)"});
  t.push_back({.key = "sonar_depth_m", .label = "Sonar depth",
               .type = T::Double, .unit = "m", .default_value = -1.0,
               .min = -1.0, .max = 100.0, .step = 0.01, .stage = sonar, .group = "Sonar",
               .help = "sonar depth below the surface for the surface rejections; -1 = the "
                       "mission's"});
  t.push_back({.key = "sonar_surface_margin_m", .label = "Surface margin",
               .type = T::Double, .unit = "m",
               .default_value = S.water.margin_m, .min = 0.0, .max = 5.0, .step = 0.01,
               .stage = sonar, .group = "Sonar",
               .help = "echoes within this of the surface range count as the surface"});
  t.push_back({.key = "sonar_prob_hit", .label = "Sonar hit probability",
               .type = T::Double, .default_value = O.prob_hit,
               .min = 0.51, .max = 0.99, .step = 0.01, .stage = sonar, .group = "Sonar",
               .help = "sonar grid: P(occupied | return in voxel)"});
  t.push_back({.key = "sonar_prob_miss", .label = "Sonar miss probability",
               .type = T::Double, .default_value = O.prob_miss,
               .min = 0.01, .max = 0.49, .step = 0.01, .stage = sonar, .group = "Sonar",
               .help = "sonar grid: P(occupied | beam passes through voxel)"});
  t.push_back({.key = "sonar_interval_m", .label = "Update interval: distance",
               .type = T::Double, .unit = "m",
               .default_value = O.interval_m, .min = 0.0, .max = 10.0, .step = 0.01,
               .stage = sonar, .group = "Sonar",
               .help = "a voxel is updated at most once while the sonar moves less than this"});
  t.push_back({.key = "sonar_interval_deg", .label = "Update interval: turn",
               .type = T::Double, .unit = "deg",
               .default_value = O.interval_deg, .min = 0.0, .max = 90.0, .step = 0.1,
               .stage = sonar, .group = "Sonar",
               .help = "... and turns less than this"});
  t.push_back({.key = "sonar_aperture_deg", .label = "Elevation aperture",
               .type = T::Double, .unit = "deg",
               .default_value = O.aperture_deg, .min = 0.0, .max = 30.0, .step = 0.1,
               .stage = sonar, .group = "Sonar",
               .help = "elevation aperture: the beam footprint inserted into the grid"});
}

}  // namespace

// Sonar (Sec. 4.3, Algorithm 3)
void addSonarRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const char* sonar = kStageSonar;
  t.push_back({.key = "sonar_to_lidar_translation_m", .label = "Sonar-to-LiDAR translation",
               .type = T::Vec3, .unit = "m",
               .default_value = json::array({0.0, 0.0, 0.0}), .min = -100.0, .max = 100.0,
               .step = 0.01, .stage = sonar, .group = "Sonar", .advanced = false,
               .help = "sonar-to-LiDAR translation b (Eq. 5); default: the mission's value"});
  t.push_back({.key = "sonar_to_lidar_rpy_deg", .label = "Sonar-to-LiDAR roll, pitch, yaw",
               .type = T::Vec3, .unit = "deg",
               .default_value = json::array({0.0, 0.0, 0.0}), .min = -360.0, .max = 360.0,
               .step = 0.1, .stage = sonar, .group = "Sonar", .advanced = false,
               .help = "sonar-to-LiDAR roll, pitch, yaw R (Eq. 5); default: the mission's value"});
  const sonar::DetectorParams D;
  t.push_back({.key = "sonar_detector", .label = "Echo detector",
               .type = T::Choice, .default_value = sonar::kDefaultDetector,
               .choices = sonar::detectorNames(), .stage = sonar, .group = "Sonar",
               .advanced = false,
               .help = "echo detector (docs/sonar.md \"Detection\"); regions = the paper's filter"});
  t.push_back({.key = "sonar_clusters", .label = "Background clusters",
               .type = T::Int, .default_value = D.regions.regions,
               .min = 1, .max = 64, .step = 1, .stage = sonar, .group = "Sonar",
               .help = "regions detector: background-filter clusters (Sec. 4.3: 6)"});
  t.push_back({.key = "sonar_cfar_pfa", .label = "CFAR false-alarm rate",
               .type = T::Double, .default_value = D.cfar.pfa,
               .min = 1e-7, .max = 0.1, .step = 1e-5, .stage = sonar, .group = "Sonar",
               .help = "CFAR detectors: false alarms per cell, calibrated on the background"});
  t.push_back({.key = "sonar_edge_pfa", .label = "Edge false-alarm rate",
               .type = T::Double, .default_value = D.beam.pfa,
               .min = 1e-7, .max = 0.1, .step = 1e-5, .stage = sonar, .group = "Sonar",
               .help = "edge and peak detectors: false alarms per cell, calibrated likewise"});
  t.push_back({.key = "sonar_support_beams", .label = "Support beams",
               .type = T::Int, .default_value = D.support.beams,
               .min = 1, .max = 32, .step = 1, .stage = sonar, .group = "Sonar",
               .help = "neighbour support: beams looked at on each side of a detection"});
  t.push_back({.key = "sonar_support_bins", .label = "Support range bins",
               .type = T::Int, .default_value = D.support.bins,
               .min = 0, .max = 100, .step = 1, .stage = sonar, .group = "Sonar",
               .help = "neighbour support: largest range difference, bins"});
  t.push_back({.key = "sonar_support_min", .label = "Supporting beams required",
               .type = T::Int, .default_value = D.support.min_beams,
               .min = 0, .max = 64, .step = 1, .stage = sonar, .group = "Sonar",
               .help = "neighbour support: neighbouring beams that must also detect (0: off)"});
  t.push_back({.key = "sonar_min_range_m", .label = "Sonar minimum range",
               .type = T::Double, .unit = "m",
               .default_value = D.near.min_range_m, .min = 0.0, .max = 100.0, .step = 0.01,
               .stage = sonar, .group = "Sonar",
               .help = "every detector: no echo nearer than this (transmit ring-down)"});
  t.push_back({.key = "sonar_ringdown_factor", .label = "Ring-down factor", .type = T::Double,
               .default_value = D.near.ringdown_factor, .min = 0.0, .max = 100.0, .step = 0.1,
               .stage = sonar, .group = "Sonar",
               .help = "every detector: leading background bins above this x the level after "
                       "them are ring-down, no echo (0: off)"});
  addSonarPlacementRows(t);
}
// clang-format on
#pragma GCC diagnostic pop

}  // namespace wl::parameter_rows
