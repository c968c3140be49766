#include "core/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/common/version.hpp"
#include "core/io/mission.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/sim/mission_truth.hpp"
#include "core/sim/observed_surface.hpp"
#include "core/sim/ray_caster.hpp"
#include "core/sim/scene.hpp"
#include "core/sim/sea_state.hpp"
#include "core/sim/vehicle.hpp"
#include "core/sonar/echo_truth.hpp"

namespace fs = std::filesystem;

namespace wl::sim {

Rig Rig::standard() {
  Rig r;
  // LiDAR upside down on a mast 1.1 m above the waterline (seed paper Fig. 2(b)).
  r.T_vehicle_lidar = poseFromXyzRpyDeg({0.0, 0.0, 1.1}, {180.0, 0.0, 0.0});
  // Sonar below the hull on the starboard side (Fig. 2(c)): sonar x (fan centre) points
  // to starboard and 20 degrees down, sonar y forward, the fan spans the vertical plane
  // across the vehicle. Columns of R are the sonar axes in the vehicle frame.
  const double dip = 20.0 * M_PI / 180;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -std::cos(dip), -std::sin(dip));
  R.col(1) = Eigen::Vector3d(1, 0, 0);
  R.col(2) = R.col(0).cross(R.col(1));
  r.T_vehicle_sonar = Pose::Identity();
  r.T_vehicle_sonar.linear() = R;
  r.T_vehicle_sonar.translation() = Eigen::Vector3d(0.3, -0.25, -0.35);
  return r;
}

namespace {

std::string numbered(int i, const char* ext) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.%s", i, ext);
  return name;
}

void prepareOutput(const fs::path& out) {
  if (out.empty()) throw UsageError("simulate: --out DIR is required");
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw UsageError("simulate: " + out.string() + " is not a folder");
    const bool previous_mission = fs::exists(out / "mission.json");
    if (!previous_mission && !fs::is_empty(out))
      throw UsageError("simulate: " + out.string() +
                       " is not empty and holds no mission; choose an empty or new folder");
    // Replace a previous mission completely so no stale scan survives.
    fs::remove(out / "mission.json");
    for (const char* sub : {"lidar", "sonar", "truth"}) fs::remove_all(out / sub);
  }
  for (const char* sub : {"lidar", "sonar", "truth"}) fs::create_directories(out / sub);
}

WaterPlane waterInStructure(const Pose& T_ws, double water_level_m) {
  // World height above water of x_s: (R x_s + t).z - level.
  WaterPlane w;
  w.normal = T_ws.linear().row(2).transpose();
  w.offset = T_ws.translation().z() - water_level_m;
  return w;
}

void checkOptions(const SimOptions& o) {
  if (!(o.duration_s > 0) || o.duration_s > 3600)
    throw UsageError("simulate: --duration must be in (0, 3600] seconds");
  if (!(o.lidar_rate_hz > 0) || o.lidar_rate_hz > 50)
    throw UsageError("simulate: --rate-hz must be in (0, 50]");
  if (o.azimuth_steps < 16 || o.azimuth_steps > 20000)
    throw UsageError("simulate: --azimuth-steps must be in [16, 20000]");
  if (!(o.sonar_rate_hz > 0) || o.sonar_rate_hz > 60)
    throw UsageError("simulate: sonar rate must be in (0, 60] Hz");
  if (std::find(sceneNames().begin(), sceneNames().end(), o.scene) == sceneNames().end())
    throw UsageError("simulate: unknown scene '" + o.scene + "' (jetty, platform or boat)");
}

// The simulated world, fixed for the whole mission: the sea, the structure and its
// motion, the vehicle's track, the rig and the ray casters of the structure and seabed.
struct World {
  const SimOptions& o;
  const SeaState& sea;
  const Scene& scene;
  const VehicleTrack& track;
  const Rig& rig;
  const RayCaster& structure;
  const RayCaster& seabed;
};

// What the mission's sensors produced so far: the mission file's entries, the ground
// truth, the observed truth surface (truth/observed.ply, docs/formats.md) and the counts.
struct Record {
  Mission mission;
  MissionTruth truth;
  ObservedSurface observed;
  SimSummary sum;
  std::vector<std::size_t> points;  // returns per LiDAR scan
  double cast_s = 0, observed_s = 0;
  std::vector<Eigen::Vector3f> exact_hits;  // of the last scan or ping
};

// Work units of the progress bar: one per scan, one per 8 pings, one for the truth.
struct Work {
  std::size_t scans = 0, pings = 0;
  std::uint64_t total() const { return scans + pings / 8 + 1; }
};

// LiDAR scans 0..work.scans-1 at the LiDAR rate: lidar/NNNNNN.pcd, their truth poses.
void simulateLidar(const World& w, const LidarSpec& lidar, const Work& work, Record& r,
                   Progress& progress) {
  for (std::size_t k = 0; k < work.scans; ++k) {
    progress.update(k, work.total(),
                    "LiDAR scan " + std::to_string(k + 1) + "/" + std::to_string(work.scans));
    const double t = static_cast<double>(k) / lidar.rate_hz;
    const double level = w.sea.waterLevel(t);
    const Pose T_ws = w.scene.motion.at(t, level);
    const Pose T_wv = w.track.at(t);
    const Pose T_sl = T_ws.inverse() * T_wv * w.rig.T_vehicle_lidar;
    const auto c0 = std::chrono::steady_clock::now();
    LidarScanStats st;
    PointCloud cloud =
        simulateLidarScan(w.structure, w.scene.reflectivity, lidar, T_sl,
                          waterInStructure(T_ws, level), w.o.seed, k, &st, &r.exact_hits);
    r.cast_s += secondsSince(c0);
    // The observed truth surface: exact hits of the returns written below, structure
    // frame (the scene is ray cast in it), first hit per cube in scan and ray order.
    const auto c1 = std::chrono::steady_clock::now();
    r.observed.add(r.exact_hits, PointSource::Lidar);
    r.observed_s += secondsSince(c1);
    cloud.timestamp_s = t;
    const std::string rel = "lidar/" + numbered(static_cast<int>(k), "pcd");
    writePcd(w.o.out / rel, cloud, PcdEncoding::Binary);
    r.mission.scans.push_back({rel, t});
    r.truth.lidar.push_back({t, T_sl});
    r.truth.structure_world.push_back({t, T_ws});
    r.truth.vehicle_world.push_back({t, T_wv});
    r.points.push_back(st.returns);
    r.sum.lidar_rays += st.rays;
    r.sum.spurious_points += st.spurious;
  }
}

// Sonar pings on the sonar's own clock (first_s, rate error ppm): sonar/NNNNNN.pgm, the
// background image, their truth poses and hit counts.
void simulateSonar(const World& w, const SonarModel& sonar, double first_s, double ppm,
                   const Work& work, Record& r, Progress& progress) {
  SonarSpec spec;
  spec.model = sonar.model;
  spec.beams = sonar.beams;
  spec.fan_deg = sonar.fan_deg;
  spec.beam_width_deg = sonar.beam_width_deg;
  spec.range_min_m = sonar.range_min_m;
  spec.range_max_m = sonar.range_max_m;
  spec.range_bins = sonar.range_bins;
  spec.sound_speed_mps = sonar.sound_speed_mps;
  // The vehicle frame's origin is on the waterline with z up (Rig::standard).
  spec.surface_up_in_sonar = w.rig.T_vehicle_sonar.linear().transpose() * Eigen::Vector3d::UnitZ();
  spec.depth_m = -w.rig.T_vehicle_sonar.translation().z();
  spec.background = "sonar/background.pgm";
  writeSonarPgm(w.o.out / spec.background, sonarBackground(sonar, w.o.seed));
  wl::sonar::EchoTruth echoes;
  echoes.pings = static_cast<int>(work.pings);
  echoes.beams = sonar.beams;
  SonarBeamTruth beam_truth;
  for (std::size_t k = 0; k < work.pings; ++k) {
    if (k % 8 == 0)
      progress.update(work.scans + k / 8, work.total(), "sonar ping " + std::to_string(k + 1));
    const double t = first_s + static_cast<double>(k) / (sonar.rate_hz * (1 + ppm * 1e-6));
    const double level = w.sea.waterLevel(t);
    SonarTargets tg;
    tg.structure = &w.structure;
    tg.seabed = &w.seabed;
    tg.T_world_sonar = w.track.at(t) * w.rig.T_vehicle_sonar;
    tg.T_structure_sonar = w.scene.motion.at(t, level).inverse() * tg.T_world_sonar;
    tg.water_level_m = level;
    SonarPingStats st;
    SonarPing ping = simulateSonarPing(sonar, tg, w.o.seed, k, &st, &r.exact_hits, &beam_truth);
    echoes.structure_m.insert(echoes.structure_m.end(), beam_truth.structure_m.begin(),
                              beam_truth.structure_m.end());
    echoes.seabed_m.insert(echoes.seabed_m.end(), beam_truth.seabed_m.begin(),
                           beam_truth.seabed_m.end());
    const auto c1 = std::chrono::steady_clock::now();
    r.observed.add(r.exact_hits, PointSource::Sonar);
    r.observed_s += secondsSince(c1);
    ping.t = t;
    const std::string rel = "sonar/" + numbered(static_cast<int>(k), "pgm");
    writeSonarPgm(w.o.out / rel, ping);
    spec.pings.push_back({rel, t});
    r.truth.sonar.push_back({t, tg.T_structure_sonar});
    r.sum.sonar_rays += st.rays;
    r.truth.sonar_structure_hits += st.structure_hits;
    r.truth.sonar_seabed_hits += st.seabed_hits;
  }
  wl::sonar::writeEchoTruth(w.o.out / "truth/sonar_echoes.bin", echoes);
  r.mission.sonar = spec;
  r.sum.pings = work.pings;
}

// The summary's scan statistics (points per scan, empty scans, ray rate) and the
// vehicle's motion and the sea's.
void summarise(const World& w, const LidarSpec& lidar, const SeaStateProfile& sea_state,
               double current_mean_mps, Record& r) {
  SimSummary& sum = r.sum;
  if (!r.points.empty()) {
    std::vector<std::size_t> sorted = r.points;
    std::sort(sorted.begin(), sorted.end());
    sum.points_min = sorted.front();
    sum.points_max = sorted.back();
    sum.points_median = sorted[sorted.size() / 2];
    const std::size_t rays_per_scan = static_cast<std::size_t>(lidar.azimuth_steps) * lidar.lasers;
    const std::size_t empty_below = SimSummary::emptyThreshold(rays_per_scan);
    sum.empty_scans = static_cast<std::size_t>(std::count_if(
        r.points.begin(), r.points.end(), [&](std::size_t p) { return p < empty_below; }));
  }
  sum.lidar_seconds = r.cast_s;
  sum.rays_per_second = r.cast_s > 0 ? static_cast<double>(sum.lidar_rays) / r.cast_s : 0;
  sum.path_length_m = w.track.pathLengthM();
  sum.max_cross_track_m = w.track.maxCrossTrackM();
  sum.max_roll_deg = w.track.maxRollDeg();
  sum.max_tilt_deg = w.track.maxTiltDeg();
  sum.sea_state = sea_state.name;
  sum.current_mean_mps = current_mean_mps;
  sum.wakes = static_cast<std::size_t>(
      std::count_if(w.sea.wakes().begin(), w.sea.wakes().end(),
                    [&](const Wake& wake) { return wake.t0_s < w.o.duration_s; }));
}

}  // namespace

SimSummary simulateMission(const SimOptions& o, Progress& progress) {
  checkOptions(o);
  const SeaStateProfile& sea_state = seaStateProfile(o.sea);  // UsageError for unknown names
  const auto t_start = std::chrono::steady_clock::now();
  prepareOutput(o.out);

  // Independent random streams per sub-system (rng.hpp).
  Rng root(o.seed);
  Rng sea_rng = root.fork(1), scene_rng = root.fork(2), clock_rng = root.fork(3);
  // Every sea state makes the same draws in the same order; only their ranges differ.
  SeaParams sea_params = sea_state.sea;
  sea_params.current_mean_mps =
      sea_rng.uniform(sea_state.current_mean_min_mps, sea_state.current_mean_max_mps);
  const SeaState sea(sea_params, sea_rng.fork(7), o.duration_s);
  Scene scene = makeScene(o.scene, scene_rng, sea.waterLevel(0.5 * o.duration_s));
  scene.speed_mps *= sea_state.speed_factor;
  VehicleParams vehicle;
  vehicle.max_turn_rate_deg_s = sea_state.max_turn_rate_deg_s;
  const VehicleTrack track = VehicleTrack::simulate(scene, sea, o.duration_s, vehicle);
  const Rig rig = Rig::standard();
  const RayCaster structure(scene.mesh);
  const RayCaster seabed(scene.seabed);
  const World world{o, sea, scene, track, rig, structure, seabed};

  LidarSpec lidar;
  lidar.rate_hz = o.lidar_rate_hz;
  lidar.azimuth_steps = o.azimuth_steps;
  SonarModel sonar;
  sonar.rate_hz = o.sonar_rate_hz;
  // The sonar runs on its own clock: a phase offset and a small rate error against the
  // LiDAR; ping times are reported on the mission (LiDAR) clock.
  const double sonar_first_s = clock_rng.uniform(0.0, 1.0 / sonar.rate_hz);
  const double sonar_ppm = clock_rng.uniform(-80.0, 80.0);

  Record r;
  r.mission.root = o.out;
  r.mission.name = o.scene + "-seed" + std::to_string(o.seed);
  if (sea_state.name != kDefaultSeaState) r.mission.name += "-" + sea_state.name;
  r.mission.created_by = std::string("waterline-cli simulate ") + kVersion;
  r.mission.lidar_model = lidar.model;
  r.mission.lidar_rate_hz = lidar.rate_hz;
  r.mission.sonar_to_lidar = rig.sonarToLidar();

  Work work;
  work.scans = static_cast<std::size_t>(std::ceil(o.duration_s * lidar.rate_hz - 1e-9));
  if (o.sonar)
    work.pings = static_cast<std::size_t>(std::max(
        0.0,
        std::ceil((o.duration_s - sonar_first_s) * sonar.rate_hz * (1 + sonar_ppm * 1e-6) - 1e-9)));
  progress.setStage("simulate");

  simulateLidar(world, lidar, work, r, progress);
  if (o.sonar) simulateSonar(world, sonar, sonar_first_s, sonar_ppm, work, r, progress);

  progress.update(work.total() - 1, work.total(), "ground truth");
  r.sum.scans = work.scans;
  summarise(world, lidar, sea_state, sea_params.current_mean_mps, r);
  r.truth.points_per_scan = r.points;
  const auto c_truth = std::chrono::steady_clock::now();
  r.observed.write(o.out / "truth/observed.ply");
  r.observed_s += secondsSince(c_truth);
  r.sum.observed_points = r.observed.size();
  r.sum.observed_seconds = r.observed_s;
  writeTruth(o.out, o, scene, sea, rig, lidar, sonar, sonar_first_s, sonar_ppm, r.sum, r.truth);
  // mission.json last: a mission is complete only once it exists.
  writeMissionJson(r.mission);
  r.sum.wall_seconds = secondsSince(t_start);
  progress.update(work.total(), work.total(), "done");
  return r.sum;
}

}  // namespace wl::sim
