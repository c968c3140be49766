#include "core/sim/mission_truth.hpp"

#include <algorithm>

#include "core/io/atomic_file.hpp"
#include "core/io/mission.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"

namespace wl::sim {

namespace {

nlohmann::json framesJson() {
  return {{"structure",
           "z up; z = 0 the mean-tide water level (jetty) or the floating waterline "
           "(platform, boat); truth poses are relative to it"},
          {"world", "z up, z = 0 mean sea level; sea bed and currents live here"},
          {"vehicle", "x forward, y port, z up, origin on the waterline"},
          {"lidar", "HDL-64E sensor frame at the start of each revolution"},
          {"sonar", "x fan centre, fan in the x-z plane, beam angle from x toward z (Eqs. 2-4)"}};
}

nlohmann::json structureJson(const Scene& scene) {
  const std::size_t submerged = static_cast<std::size_t>(
      std::count(scene.mesh.face_submerged.begin(), scene.mesh.face_submerged.end(), 1));
  return {{"mesh", "truth/structure.ply"},  {"faces", scene.mesh.faces.size()},
          {"faces_submerged", submerged},   {"waterline_split_m", scene.waterline_split_m},
          {"parameters", scene.parameters}, {"motion", scene.motion.toJson()}};
}

nlohmann::json lengthsJson(const Scene& scene) {
  const auto& c = scene.lengths;
  return {{"L_m", c.L_m},
          {"W_m", c.W_m},
          {"D_m", c.D_m},
          {"L_over_W", c.W_m > 0 ? c.L_m / c.W_m : 0.0},
          {"L_over_D", c.D_m > 0 ? c.L_m / c.D_m : 0.0},
          {"definitions", {{"L", c.L_def}, {"W", c.W_def}, {"D", c.D_def}}}};
}

nlohmann::json lidarJson(const LidarSpec& lidar) {
  return {{"model", lidar.model},
          {"lasers", lidar.lasers},
          {"azimuth_steps", lidar.azimuth_steps},
          {"rate_hz", lidar.rate_hz},
          {"range_noise_m", lidar.range_noise_m},
          {"min_range_m", lidar.min_range_m},
          {"max_range_m", lidar.max_range_m},
          {"spurious_water_prob", lidar.spurious_water_prob},
          {"elevations_deg", lidar.elevationsDeg()},
          {"mount", "inverted (roll 180 deg), 1.1 m above the waterline"}};
}

nlohmann::json sonarJson(const SonarModel& sonar, double first_ping_s, double rate_ppm,
                         const MissionTruth& truth) {
  return {{"model", sonar.model},
          {"rate_hz", sonar.rate_hz},
          {"first_ping_s", first_ping_s},
          {"rate_error_ppm", rate_ppm},
          {"timestamps", "mission (LiDAR) clock"},
          {"rays_per_beam", sonar.rays_across * sonar.rays_along},
          {"trajectory", "truth/sonar_trajectory.tum"},
          {"structure_ray_hits", truth.sonar_structure_hits},
          {"seabed_ray_hits", truth.sonar_seabed_hits}};
}

nlohmann::json scansJson(const SimSummary& sum, const MissionTruth& truth) {
  return {{"count", sum.scans},
          {"points_min", sum.points_min},
          {"points_median", sum.points_median},
          {"points_max", sum.points_max},
          {"empty_scans", sum.empty_scans},
          {"spurious_points", sum.spurious_points},
          {"points_per_scan", truth.points_per_scan}};
}

// The sea bed in the structure frame, so that evaluate leaves sonar returns from it out of
// the structure's accuracy (docs/metrics.md "The sea bed"). Exact for a fixed structure;
// a floating one moves over the bed, so this is the bed under it at mid-mission.
void writeSeabedInStructure(const std::filesystem::path& file, const SimOptions& o,
                            const Scene& scene, const SeaState& sea) {
  const double t = 0.5 * o.duration_s;
  const Pose T_sw = scene.motion.at(t, sea.waterLevel(t)).inverse();
  TriangleMesh bed = scene.seabed;
  for (auto& v : bed.vertices) v = (T_sw * v.cast<double>()).cast<float>();
  writePlyMesh(file, bed);
}

}  // namespace

void writeTruth(const std::filesystem::path& out, const SimOptions& o, const Scene& scene,
                const SeaState& sea, const Rig& rig, const LidarSpec& lidar,
                const SonarModel& sonar, double sonar_first_ping_s, double sonar_rate_ppm,
                const SimSummary& sum, const MissionTruth& truth) {
  writeTum(out / "truth/trajectory.tum", truth.lidar);
  writeTum(out / "truth/structure_in_world.tum", truth.structure_world);
  writeTum(out / "truth/vehicle_in_world.tum", truth.vehicle_world);
  if (o.sonar) writeTum(out / "truth/sonar_trajectory.tum", truth.sonar);
  writePlyMesh(out / "truth/structure.ply", scene.mesh);
  if (o.sonar) writeSeabedInStructure(out / "truth/seabed.ply", o, scene, sea);

  nlohmann::json j;
  j["format"] = "waterline-truth";
  j["format_version"] = 1;
  j["scene"] = scene.name;
  j["seed"] = o.seed;
  j["duration_s"] = o.duration_s;
  j["frames"] = framesJson();
  j["structure"] = structureJson(scene);
  j["characteristic_lengths"] = lengthsJson(scene);
  j["sonar_to_lidar"] = extrinsicsToJson(rig.sonarToLidar());
  j["lidar_to_vehicle"] = extrinsicsToJson(rig.T_vehicle_lidar);
  j["sonar_to_vehicle"] = extrinsicsToJson(rig.T_vehicle_sonar);
  j["lidar"] = lidarJson(lidar);
  if (o.sonar) j["sonar"] = sonarJson(sonar, sonar_first_ping_s, sonar_rate_ppm, truth);
  j["sea"] = sea.toJson();
  j["sea"]["sea_state"] = seaStateProfile(o.sea).toJson();
  j["vehicle"] = {{"speed_mps", scene.speed_mps},
                  {"path_length_m", sum.path_length_m},
                  {"max_cross_track_m", sum.max_cross_track_m},
                  {"max_roll_deg", sum.max_roll_deg},
                  {"max_tilt_deg", sum.max_tilt_deg}};
  j["trajectories"] = {{"lidar", "truth/trajectory.tum"},
                       {"structure_in_world", "truth/structure_in_world.tum"},
                       {"vehicle_in_world", "truth/vehicle_in_world.tum"}};
  j["scans"] = scansJson(sum, truth);
  AtomicFile f(out / "truth/truth.json");
  f.stream() << j.dump(2) << "\n";
  f.commit();
}

}  // namespace wl::sim
