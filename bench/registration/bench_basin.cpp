// Convergence basin of our ICP beside Open3D's point-to-plane ICP and GICP, from the same
// perturbed starts, with the same correspondence bound and iteration cap.
//
// Pairs: simulated LiDAR scans 1 s apart (jetty, platform, boat missions; target = scan i,
// source = scan j, both prepared as the pipeline does: range crop + voxelDownsample at
// cell_size_m; truth from truth/trajectory.tum) and the Stanford bunny's neighbouring scans
// (bun.conf poses). Every length of the bunny's runs (bounds, start translations, voxel
// map, kernel and convergence scales) is the LiDAR one times kBunnyLengthScale (its
// ~0.15 m extent against a jetty's tens of metres); its sub-sampling cell is --bunny-cell
// (3 mm: ~3.4k points a scan, the simulated scans' 0.3-3.2k; the scaled 1.8 mm gives
// ~8k and a voxel-map call of 1-3 s).
//
// Starts: T0 = T_true * D, D = (rotation by r about a random unit axis, translation by t
// along a random unit vector), both in the source scan's frame (LiDAR: about the sensor;
// bunny: about bun.conf's scan-frame origin at the turntable, ~10 cm from the bunny's
// centroid). Magnitudes t in {0, 0.25, 0.5, 1.0} m (bunny: x kBunnyLengthScale) x r in
// {0, 2.5, 5, 10} deg, K directions each (std::mt19937_64 seeded with --seed, directions
// drawn cell by cell in that order); the (0, 0) cell is one start. The same starts (same
// D) for every pair and every method.
//
// Success: the final error E = T_true^-1 T_est has |translation| < 5 cm (bunny 2 mm) and
// rotation angle < 0.5 deg. "Same minimum": the same thresholds between the result and
// the method's own result from the true pose (its basin, whatever its bias). Per method,
// bound, data set and start magnitude: both rates, median final error of the successes,
// median wall time of one call from the clouds (target k-d tree, normals / covariances and
// voxel map built inside the timed call for every method, nothing cached across starts).
//
// Open3D runs in bench/registration/basin_open3d.py (python3-open3d) in its own process,
// beside our methods (--threads 1 each: the two share the machine's cores), from the
// clouds and starts this program writes to --work; its transforms are scored here with the
// same code as ours.
//   bench_basin [--missions DIR] [--k 5] [--threads 1]
//               [--out bench/results/registration_basin.json]
#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <thread>

#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/online_registration.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_grid.hpp"
#include "core/registration/voxel_map.hpp"
#include "tests/registration/bunny_poses.hpp"

using namespace wl;
namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kBunnyLengthScale = 0.01;  // bunny length = LiDAR length x this
// Success thresholds (LiDAR; the bunny's translation threshold is its acceptance bound of
// tests/registration/test_icp_real_data, 2 mm, not 5 cm x kBunnyLengthScale = 0.5 mm).
constexpr double kSuccessLidarM = 0.05, kSuccessBunnyM = 0.002, kSuccessDeg = 0.5;
const double kStartTransM[] = {0.0, 0.25, 0.5, 1.0};  // LiDAR units
const double kStartRotDeg[] = {0.0, 2.5, 5.0, 10.0};

// One registration problem: source -> target with a known answer.
struct BasinPair {
  std::string name;
  std::string set;            // "simulated" or "real"
  PointCloud target, source;  // prepared, points only (no normals: each method estimates its own)
  Pose truth = Pose::Identity();  // source -> target
  double length_scale = 1.0;      // 1 (LiDAR) or kBunnyLengthScale
  double success_m = kSuccessLidarM;
  // LiDAR pairs: the scans as the pipeline's registration sees them and its parameters,
  // for methods that run the whole per-scan registration.
  std::optional<PreparedScan> target_scan, source_scan;
  const RegistrationParams* params = nullptr;
};

// One start of one pair, with the budget every method gets from it.
struct Start {
  int id = 0;
  double trans_m = 0, rot_deg = 0;  // nominal magnitude cell (LiDAR units)
  Pose initial = Pose::Identity();  // source -> target
  double bound_m = 1.5;             // correspondence bound (already scaled for the pair)
  int max_iterations = 60;
};

// The perturbation of one start before scaling: unit directions.
struct StartRule {
  int id = 0;
  double trans_m = 0, rot_deg = 0;
  Eigen::Vector3d t_dir = Eigen::Vector3d::UnitX(), r_axis = Eigen::Vector3d::UnitZ();
};

using MethodFn = std::function<Pose(const BasinPair&, const Start&)>;
struct Method {
  std::string name;
  std::string description;
  MethodFn run;
};

// The pipeline's ICP settings (parameter table defaults) with the pair's lengths scaled.
IcpParams pipelineIcp(const BasinPair& pair, const Start& s) {
  IcpParams p = pair.params->fine.icp;
  p.max_correspondence_m = s.bound_m;
  p.max_iterations = s.max_iterations;
  p.kernel_scale_m *= pair.length_scale;
  p.convergence_translation_m *= pair.length_scale;
  p.overlap_distance_m *= pair.length_scale;
  return p;
}

// (a) point-to-plane against the target cloud (k-d tree, PCA normals of 20 neighbours),
// with the pipeline's kernel (Huber 0.1 m), damping, step clamp and point rows.
Pose wlPlaneKdTree(const BasinPair& pair, const Start& s) {
  return icp(pair.target, pair.source, s.initial, pipelineIcp(pair, s)).transform;
}

// (b) the pipeline's fine stage: the same ICP against a VoxelMap of the target scan
// (map_voxel_m 0.5 m, map_points_per_voxel 30; bunny scaled), built inside the call.
Pose wlPlaneVoxelMap(const BasinPair& pair, const Start& s) {
  VoxelMap map(pair.params->map.voxel_m * pair.length_scale, pair.params->map.points_per_voxel);
  map.insert(pair.target, Pose::Identity());
  return icp(map, pair.source, s.initial, pipelineIcp(pair, s)).transform;
}

// (c) Eq. (1) as the paper has it: point-to-point, no kernel (a Huber scale of 0.1 m is
// below the ~0.2 m residuals ring sampling leaves, see docs/registration.md).
Pose wlPointKdTree(const BasinPair& pair, const Start& s) {
  IcpParams p = pipelineIcp(pair, s);
  p.metric = IcpMetric::PointToPoint;
  p.kernel = RobustKernel::None;
  return icp(pair.target, pair.source, s.initial, p).transform;
}

// (d) plane-to-plane (generalized ICP) against the VoxelMap: the fine stage with
// icp_metric = plane_to_plane.
Pose wlGicpVoxelMap(const BasinPair& pair, const Start& s) {
  VoxelMap map(pair.params->map.voxel_m * pair.length_scale, pair.params->map.points_per_voxel);
  map.insert(pair.target, Pose::Identity());
  IcpParams p = pipelineIcp(pair, s);
  p.metric = IcpMetric::PlaneToPlane;
  return icp(map, pair.source, s.initial, p).transform;
}

// (e) the whole per-scan registration of Algorithm 1 (attitude search, coarse stage, fine
// stage with hypotheses, rejection) with the target scan as the map and the start as the
// prediction (LiDAR pairs only). A rejected registration returns the start.
Pose wlFullRegistration(const BasinPair& pair, const Start& s) {
  if (!pair.target_scan || !pair.source_scan) return s.initial;
  OnlineRegistration reg(*pair.params);
  reg.add(*pair.target_scan, ScanRole::Map);
  const ScanRecord r =
      reg.addFrom(*pair.source_scan, s.initial, ScanRole::Track, /*search_attitude=*/true);
  return hasPose(r.status) ? reg.trajectory().back().pose : s.initial;
}

// Our methods. Each is (pair, start) -> estimated source -> target pose; the table row
// reports it for every bound. Open3D's methods are in basin_open3d.py.
const std::vector<Method>& methods() {
  static const std::vector<Method> table = {
      {"wl_p2plane_kdtree", "ours: point-to-plane, k-d tree target, Huber", wlPlaneKdTree},
      {"wl_p2plane_voxelmap", "ours: pipeline fine stage, VoxelMap target, Huber", wlPlaneVoxelMap},
      {"wl_p2point_kdtree", "ours: point-to-point, k-d tree target, no kernel", wlPointKdTree},
      {"wl_gicp_voxelmap", "ours: plane-to-plane (generalized ICP), VoxelMap target",
       wlGicpVoxelMap},
      {"wl_full_registration",
       "ours: Algorithm 1's per-scan registration (attitude search + coarse + fine)",
       wlFullRegistration},
  };
  return table;
}

std::vector<StartRule> drawStarts(int k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  auto unit = [&] {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(g(rng), g(rng), g(rng));
    while (v.norm() < 1e-9);
    return Eigen::Vector3d(v.normalized());
  };
  std::vector<StartRule> out;
  for (double t : kStartTransM)
    for (double r : kStartRotDeg) {
      const int n = (t == 0 && r == 0) ? 1 : k;
      for (int i = 0; i < n; ++i) {
        StartRule s;
        s.id = static_cast<int>(out.size());
        s.trans_m = t;
        s.rot_deg = r;
        s.t_dir = unit();
        s.r_axis = unit();
        out.push_back(s);
      }
    }
  return out;
}

Pose perturbation(const StartRule& r, double length_scale) {
  Pose d = Pose::Identity();
  d.linear() = Eigen::AngleAxisd(r.rot_deg * M_PI / 180.0, r.r_axis).toRotationMatrix();
  d.translation() = r.t_dir * (r.trans_m * length_scale);
  return d;
}

PointCloud pointsOnly(const PointCloud& c) {
  PointCloud out;
  out.points = c.points;
  out.timestamp_s = c.timestamp_s;
  return out;
}

// Scans i and j (j ~ gap later) of each requested time of a mission.
std::vector<BasinPair> simulatedPairs(const fs::path& mission, const std::string& scene,
                                      const std::vector<double>& times_s, double gap_s,
                                      const RegistrationParams& rp) {
  const ScanSequence seq = ScanSequence::open(mission);
  const fs::path tum = mission / "truth" / "trajectory.tum";
  if (!fs::exists(tum)) throw InputError(tum, "missing: the mission has no truth trajectory");
  const Trajectory truth = readTum(tum);
  auto nearest = [&](double t) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < seq.size(); ++i)
      if (std::abs(seq.timestamp(i) - t) < std::abs(seq.timestamp(best) - t)) best = i;
    return best;
  };
  std::vector<BasinPair> out;
  for (double t : times_s) {
    const std::size_t i = nearest(seq.timestamp(0) + t), j = nearest(seq.timestamp(i) + gap_s);
    if (i == j) continue;
    PreparedScan si = prepareScan(seq.load(i), i, rp), sj = prepareScan(seq.load(j), j, rp);
    if (si.sampled.empty() || sj.sampled.empty()) {
      std::fprintf(stderr, "bench_basin: skipping %s / %s: too few points after the range crop\n",
                   seq.file(i).string().c_str(), seq.file(j).string().c_str());
      continue;
    }
    BasinPair p;
    p.name = scene + " " + std::to_string(j) + "->" + std::to_string(i);
    p.set = "simulated";
    p.target = pointsOnly(si.sampled);
    p.source = pointsOnly(sj.sampled);
    p.truth = interpolate(truth, seq.timestamp(i)).inverse() * interpolate(truth, seq.timestamp(j));
    p.target_scan = std::move(si);
    p.source_scan = std::move(sj);
    p.params = &rp;
    out.push_back(std::move(p));
  }
  return out;
}

// The neighbouring pairs of tests/registration/test_icp_real_data.
std::vector<BasinPair> bunnyPairs(const fs::path& data, int count, double cell_m,
                                  const RegistrationParams& rp) {
  const fs::path dir = data / "stanford_bunny" / "data";
  const auto poses = bunny::readBunConf(dir / "bun.conf");
  const std::pair<const char*, const char*> pairs[] = {{"bun000.ply", "bun045.ply"},
                                                       {"bun045.ply", "bun090.ply"},
                                                       {"bun180.ply", "bun270.ply"},
                                                       {"bun270.ply", "bun315.ply"},
                                                       {"bun315.ply", "bun000.ply"}};
  std::vector<BasinPair> out;
  for (const auto& [t, s] : pairs) {
    if (static_cast<int>(out.size()) >= count) break;
    BasinPair p;
    p.name = std::string("bunny ") + s + "->" + t;
    p.set = "real";
    p.target = pointsOnly(voxelDownsample(readPlyCloud(dir / t), cell_m));
    p.source = pointsOnly(voxelDownsample(readPlyCloud(dir / s), cell_m));
    p.truth = poses.at(t).inverse() * poses.at(s);
    p.length_scale = kBunnyLengthScale;
    p.success_m = kSuccessBunnyM;
    p.params = &rp;
    out.push_back(std::move(p));
  }
  return out;
}

json poseJson(const Pose& p) {
  json a = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.push_back(p.matrix()(r, c));
  return a;
}

Pose poseFromJson(const json& a) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) p.matrix()(r, c) = a.at(4 * r + c).get<double>();
  return p;
}

struct Outcome {
  Pose estimate = Pose::Identity();
  double err_m = 0, err_deg = 0, wall_ms = 0;
  bool success = false;
  bool same_minimum = false;  // ends where the method ends from the true pose (start 0)
};

bool samePose(const BasinPair& pair, const Pose& a, const Pose& b) {
  const Pose d = a.inverse() * b;
  return d.matrix().allFinite() && d.translation().norm() < pair.success_m &&
         rotationAngleDeg(d.linear()) < kSuccessDeg;
}

Outcome score(const BasinPair& pair, const Pose& est, double wall_ms) {
  Outcome o;
  o.estimate = est;
  o.wall_ms = wall_ms;
  const Pose e = pair.truth.inverse() * est;
  o.err_m = e.translation().norm();
  o.err_deg = rotationAngleDeg(e.linear());
  if (!std::isfinite(o.err_m) || !std::isfinite(o.err_deg) || !e.matrix().allFinite()) {
    o.err_m = o.err_deg = std::numeric_limits<double>::infinity();
  }
  o.success = o.err_m < pair.success_m && o.err_deg < kSuccessDeg;
  return o;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string cellName(double t, double r) {
  char b[64];
  std::snprintf(b, sizeof b, "%.2g m / %.3g deg", t, r);
  return b;
}

std::string rowName(const std::string& method, double bound_lidar_m) {
  char b[32];
  std::snprintf(b, sizeof b, " @%.2g m", bound_lidar_m);
  return method + b;
}

// 1-minute load average of the machine (other users' jobs inflate the wall times).
double loadAverage() {
  double l = -1;
  std::ifstream("/proc/loadavg") >> l;
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Convergence basin of our ICP beside Open3D point-to-plane ICP and GICP"};
  fs::path data = WATERLINE_DATA_DIR;
  fs::path missions = fs::path(WATERLINE_BINARY_DIR) / "basin_missions";
  fs::path work = fs::path(WATERLINE_BINARY_DIR) / "basin_work";
  fs::path cli = fs::path(WATERLINE_BINARY_DIR) / "bin" / "waterline-cli";
  fs::path python = "/usr/bin/python3";
  fs::path script = fs::path(WATERLINE_SOURCE_DIR) / "bench" / "registration" / "basin_open3d.py";
  std::string out_path = "bench/results/registration_basin.json";
  std::string open3d_json;
  std::vector<std::string> scenes = {"jetty", "platform", "boat"};
  std::vector<double> pair_times = {6.0, 14.0};
  std::vector<double> bounds = {1.5, 0.5};
  double duration_s = 20, gap_s = 1.0, bunny_cell_m = 0.003;
  int k = 5, bunny_count = 2, max_iterations = 60, seed = 1, sim_seed = 1, threads = 1;
  bool no_open3d = false, sequential = false;
  app.add_option("--data", data, "the shared data folder (stanford_bunny/)");
  app.add_option("--missions", missions,
                 "folder of simulated missions <scene>/ (simulated with --cli when missing)");
  app.add_option("--cli", cli, "waterline-cli, to simulate missing missions");
  app.add_option("--scenes", scenes, "simulated scenes")->delimiter(',');
  app.add_option("--duration", duration_s, "simulated mission length, s");
  app.add_option("--sim-seed", sim_seed, "simulation seed");
  app.add_option("--pair-times", pair_times, "mission times of the target scans, s")
      ->delimiter(',');
  app.add_option("--gap", gap_s, "source scan this long after the target scan, s");
  app.add_option("--bunny-pairs", bunny_count, "bunny neighbouring pairs (0-5)");
  app.add_option("--bunny-cell", bunny_cell_m,
                 "bunny sub-sampling cell, m (0: cell_size_m x the bunny's length scale, 1.8 mm)");
  app.add_option("--k", k, "random directions per start magnitude")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "seed of the start directions");
  app.add_option("--bounds", bounds, "correspondence bounds, m (LiDAR units)")->delimiter(',');
  app.add_option("--max-iterations", max_iterations, "iteration cap of every method");
  app.add_option("--work", work, "folder for the pairs' clouds, starts and Open3D results");
  app.add_option("--python", python, "interpreter with open3d");
  app.add_option("--script", script, "basin_open3d.py");
  app.add_option("--open3d-json", open3d_json, "reuse these Open3D results instead of running it");
  app.add_flag("--no-open3d", no_open3d, "our methods only");
  app.add_option("--threads", threads, "threads of every method (TBB here, OpenMP in Open3D)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--sequential", sequential,
               "run Open3D after our methods instead of beside them (one process per core)");
  app.add_option("--out", out_path, "JSON result file");
  CLI11_PARSE(app, argc, argv);

  try {
    const auto t_start = Clock::now();
    const double load_start = loadAverage();
    const tbb::global_control tbb_threads(tbb::global_control::max_allowed_parallelism,
                                          static_cast<std::size_t>(threads));
    const RegistrationParams rp = registrationParamsFrom(ParameterSet());
    std::vector<BasinPair> pairs;
    if (!(bunny_cell_m > 0)) bunny_cell_m = rp.cell_size_m * kBunnyLengthScale;
    for (const std::string& scene : scenes) {
      if (scene.empty() || scene == "none") continue;
      const fs::path dir = missions / scene;
      if (!fs::exists(dir / "mission.json")) {
        if (!fs::exists(cli))
          throw InputError(cli,
                           "missing: build waterline-cli or pass --missions with " + scene + "/");
        const std::string cmd = "\"" + cli.string() + "\" simulate --scene " + scene +
                                " --duration " + std::to_string(duration_s) + " --seed " +
                                std::to_string(sim_seed) + " --sonar off --out \"" + dir.string() +
                                "\" > /dev/null";
        std::printf("simulating %s: %s\n", scene.c_str(), cmd.c_str());
        if (std::system(cmd.c_str()) != 0) throw InputError(dir, "simulate failed: " + cmd);
      }
      for (auto& p : simulatedPairs(dir, scene, pair_times, gap_s, rp))
        pairs.push_back(std::move(p));
    }
    if (bunny_count > 0)
      for (auto& p : bunnyPairs(data, bunny_count, bunny_cell_m, rp)) pairs.push_back(std::move(p));
    const std::vector<StartRule> rules = drawStarts(k, static_cast<std::uint64_t>(seed));
    std::printf(
        "%zu pairs x %zu starts x %zu bounds; success: < %.0f mm (bunny %.0f mm) and < %.1f deg\n",
        pairs.size(), rules.size(), bounds.size(), kSuccessLidarM * 1e3, kSuccessBunnyM * 1e3,
        kSuccessDeg);

    // Work folder: clouds (binary PLY, points only) and every start for Open3D.
    fs::create_directories(work);
    json jpairs = json::array();
    for (std::size_t pi = 0; pi < pairs.size(); ++pi) {
      const BasinPair& p = pairs[pi];
      const std::string stem = "pair" + std::to_string(pi);
      writePlyCloud(work / (stem + "_target.ply"), p.target);
      writePlyCloud(work / (stem + "_source.ply"), p.source);
      json starts = json::array();
      for (const StartRule& r : rules)
        starts.push_back(
            {{"id", r.id}, {"initial", poseJson(p.truth * perturbation(r, p.length_scale))}});
      json jb = json::array();
      for (double b : bounds) jb.push_back(b * p.length_scale);
      jpairs.push_back({{"name", p.name},
                        {"set", p.set},
                        {"target", stem + "_target.ply"},
                        {"source", stem + "_source.ply"},
                        {"truth", poseJson(p.truth)},
                        {"length_scale", p.length_scale},
                        {"bounds_m", jb},
                        {"max_iterations", max_iterations},
                        {"huber_m", rp.fine.icp.kernel_scale_m * p.length_scale},
                        {"starts", starts}});
    }
    const fs::path pairs_file = work / "pairs.json";
    std::ofstream(pairs_file) << json{{"pairs", jpairs}}.dump(1) << "\n";

    // results[row][pair index][start id]
    std::map<std::string, std::vector<std::vector<Outcome>>> results;
    std::vector<std::string> row_order;
    std::map<std::string, std::string> row_desc;
    auto slot = [&](const std::string& row,
                    const std::string& desc) -> std::vector<std::vector<Outcome>>& {
      if (!results.count(row)) {
        row_order.push_back(row);
        row_desc[row] = desc;
        results[row].assign(pairs.size(), std::vector<Outcome>(rules.size()));
      }
      return results[row];
    };

    // Open3D from the same starts, in its own process (beside our methods unless
    // --sequential: with one thread each, the two share the machine's cores).
    const fs::path o3d_file = work / "open3d.json", o3d_log = work / "open3d.log";
    const std::string o3d_cmd = "OMP_NUM_THREADS=" + std::to_string(threads) + " \"" +
                                python.string() + "\" \"" + script.string() + "\" \"" +
                                pairs_file.string() + "\" \"" + o3d_file.string() + "\" > \"" +
                                o3d_log.string() + "\" 2>&1";
    const bool run_open3d = open3d_json.empty() && !no_open3d;
    int o3d_status = 0;
    std::thread o3d_thread;
    if (run_open3d) {
      fs::remove(o3d_file);
      std::printf("running %s\n", o3d_cmd.c_str());
      std::fflush(stdout);
      if (sequential)
        o3d_status = -1;  // run below
      else
        o3d_thread = std::thread([&] { o3d_status = std::system(o3d_cmd.c_str()); });
    }

    for (double b : bounds)
      for (const Method& m : methods()) slot(rowName(m.name, b), m.description);
    for (std::size_t pi = 0; pi < pairs.size(); ++pi) {
      const BasinPair& p = pairs[pi];
      std::printf("== %s: target %zu, source %zu points, true motion %.3f m %.2f deg\n",
                  p.name.c_str(), p.target.size(), p.source.size(), p.truth.translation().norm(),
                  rotationAngleDeg(p.truth.linear()));
      std::fflush(stdout);
      for (double b : bounds)
        for (const Method& m : methods()) {
          auto& res = slot(rowName(m.name, b), m.description)[pi];
          int ok = 0;
          for (const StartRule& r : rules) {
            Start s;
            s.id = r.id;
            s.trans_m = r.trans_m;
            s.rot_deg = r.rot_deg;
            s.initial = p.truth * perturbation(r, p.length_scale);
            s.bound_m = b * p.length_scale;
            s.max_iterations = max_iterations;
            const auto t0 = Clock::now();
            const Pose est = m.run(p, s);
            const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
            res[r.id] = score(p, est, ms);
            ok += res[r.id].success;
          }
          std::printf("  %-32s %3d / %zu\n", rowName(m.name, b).c_str(), ok, rules.size());
          std::fflush(stdout);
        }
    }

    json o3d;
    if (!open3d_json.empty()) {
      std::ifstream in(open3d_json);
      if (!in) throw InputError(open3d_json, "cannot open");
      o3d = json::parse(in);
    } else if (run_open3d) {
      if (sequential) o3d_status = std::system(o3d_cmd.c_str());
      if (o3d_thread.joinable()) o3d_thread.join();
      if (o3d_status != 0)
        throw InputError(script, "failed (see " + o3d_log.string() + "): " + o3d_cmd);
      std::ifstream in(o3d_file);
      if (!in) throw InputError(o3d_file, "cannot open (written by " + script.string() + ")");
      o3d = json::parse(in);
    }
    if (!o3d.is_null()) {
      for (const auto& r : o3d.at("results")) {
        const std::size_t pi = r.at("pair").get<std::size_t>();
        const int sid = r.at("start").get<int>();
        if (pi >= pairs.size() || sid < 0 || sid >= static_cast<int>(rules.size())) continue;
        const double b = r.at("bound_index").get<std::size_t>() < bounds.size()
                             ? bounds[r.at("bound_index").get<std::size_t>()]
                             : 0.0;
        const std::string row = rowName(r.at("method").get<std::string>(), b);
        slot(row, r.value("description", ""))[pi][sid] =
            score(pairs[pi], poseFromJson(r.at("transform")), r.at("wall_ms").get<double>());
      }
    }

    // Same minimum: the start ends within the success thresholds of where the same method
    // ends from the true pose (start 0, the (0, 0) cell): its basin, whatever its bias.
    for (const std::string& row : row_order)
      for (std::size_t pi = 0; pi < pairs.size(); ++pi) {
        auto& res = results[row][pi];
        if (res[0].wall_ms <= 0) continue;
        for (Outcome& o : res)
          o.same_minimum = o.wall_ms > 0 && samePose(pairs[pi], res[0].estimate, o.estimate);
      }

    // Summary per row, data set and start magnitude.
    json jrows = json::array();
    const std::vector<std::string> sets = {"simulated", "real"};
    // table[set][row][cell] = success %
    std::map<std::string, std::map<std::string, std::map<std::string, double>>> table, basin;
    for (const std::string& row : row_order) {
      for (const std::string& set : sets) {
        for (double t : kStartTransM)
          for (double rdeg : kStartRotDeg) {
            std::vector<double> em, ed, ms;
            int n = 0, ok = 0, same = 0;
            for (std::size_t pi = 0; pi < pairs.size(); ++pi) {
              if (pairs[pi].set != set) continue;
              for (const StartRule& r : rules) {
                if (r.trans_m != t || r.rot_deg != rdeg) continue;
                const Outcome& o = results[row][pi][r.id];
                if (o.wall_ms <= 0) continue;  // not run
                ++n;
                same += o.same_minimum;
                ms.push_back(o.wall_ms);
                if (o.success) {
                  ++ok;
                  em.push_back(o.err_m);
                  ed.push_back(o.err_deg);
                }
              }
            }
            if (n == 0) continue;
            const double scale = set == "real" ? kBunnyLengthScale : 1.0;
            json jr{{"method", row},
                    {"description", row_desc[row]},
                    {"set", set},
                    {"start_translation_m", t * scale},
                    {"start_rotation_deg", rdeg},
                    {"runs", n},
                    {"successes", ok},
                    {"success_rate", double(ok) / n},
                    {"same_minimum_rate", double(same) / n},
                    {"median_wall_ms", median(ms)}};
            if (ok > 0) {
              jr["median_success_error_m"] = median(em);
              jr["median_success_error_deg"] = median(ed);
            }
            jrows.push_back(jr);
            table[set][row][cellName(t, rdeg)] = 100.0 * ok / n;
            basin[set][row][cellName(t, rdeg)] = 100.0 * same / n;
          }
      }
    }
    // Per-start outcomes (thousands: in the work folder), for anyone re-scoring.
    json jruns = json::array();
    for (const std::string& row : row_order)
      for (std::size_t pi = 0; pi < pairs.size(); ++pi)
        for (const StartRule& r : rules) {
          const Outcome& o = results[row][pi][r.id];
          if (o.wall_ms <= 0) continue;
          jruns.push_back(
              {{"method", row},
               {"pair", pi},
               {"start", r.id},
               {"error_m", std::isfinite(o.err_m) ? json(o.err_m) : json(nullptr)},
               {"error_deg", std::isfinite(o.err_deg) ? json(o.err_deg) : json(nullptr)},
               {"success", o.success},
               {"same_minimum", o.same_minimum},
               {"wall_ms", o.wall_ms}});
        }
    json jp = json::array();
    for (const BasinPair& p : pairs)
      jp.push_back({{"name", p.name},
                    {"set", p.set},
                    {"target_points", p.target.size()},
                    {"source_points", p.source.size()},
                    {"true_translation_m", p.truth.translation().norm()},
                    {"true_rotation_deg", rotationAngleDeg(p.truth.linear())}});
    json js = json::array();
    for (const StartRule& r : rules)
      js.push_back({{"id", r.id},
                    {"translation_m", r.trans_m},
                    {"rotation_deg", r.rot_deg},
                    {"translation_dir", {r.t_dir.x(), r.t_dir.y(), r.t_dir.z()}},
                    {"rotation_axis", {r.r_axis.x(), r.r_axis.y(), r.r_axis.z()}}});
    const double total_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    json j{{"hardware_threads", std::thread::hardware_concurrency()},
           {"rule_starts",
            "T0 = T_true * D; D rotates by the cell's angle about a random unit axis and "
            "translates by the cell's distance along a random unit vector, in the source "
            "frame; K directions per cell from std::mt19937_64(seed), the (0,0) cell once; "
            "bunny translations x " +
                std::to_string(kBunnyLengthScale)},
           {"rule_success", "|t(T_true^-1 T_est)| < 0.05 m (bunny 0.002 m) and angle < 0.5 deg"},
           {"rule_same_minimum",
            "the same thresholds between T_est and the method's own result from the true pose"},
           {"threads", threads},
           {"open3d_beside_ours", run_open3d && !sequential},
           {"k", k},
           {"seed", seed},
           {"bounds_m_lidar_units", bounds},
           {"max_iterations", max_iterations},
           {"bunny_length_scale", kBunnyLengthScale},
           {"bunny_cell_m", bunny_cell_m},
           {"load_average_start_end", {load_start, loadAverage()}},
           {"cell_size_m", rp.cell_size_m},
           {"map_voxel_m", rp.map.voxel_m},
           {"map_points_per_voxel", rp.map.points_per_voxel},
           {"huber_m", rp.fine.icp.kernel_scale_m},
           {"simulated",
            {{"scenes", scenes},
             {"duration_s", duration_s},
             {"seed", sim_seed},
             {"pair_times_s", pair_times},
             {"gap_s", gap_s}}},
           {"open3d", o3d.is_null() ? json(nullptr) : o3d.value("settings", json::object())},
           {"total_wall_s", total_s},
           {"pairs", jp},
           {"starts", js},
           {"per_start_outcomes", (work / "runs.json").string()},
           {"rows", jrows}};
    std::ofstream(work / "runs.json") << json{{"runs", jruns}}.dump() << "\n";
    const fs::path out(out_path);
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    const fs::path tmp = out.string() + ".tmp";
    std::ofstream(tmp) << j.dump(1) << "\n";
    fs::rename(tmp, out);

    // Markdown: start magnitude x method, one table per data set and figure.
    for (const auto& [what, tab] : {std::pair<const char*, decltype(table)*>{"success", &table},
                                    {"same minimum as from the true pose", &basin}})
      for (const std::string& set : sets) {
        auto& figure = *tab;
        if (!figure.count(set)) continue;
        const double scale = set == "real" ? kBunnyLengthScale : 1.0;
        std::printf("\n%s pairs: %s %% (start translation / rotation)\n\n| start |", set.c_str(),
                    what);
        std::vector<std::string> rows;
        for (const std::string& row : row_order)
          if (figure[set].count(row)) rows.push_back(row);
        for (const auto& row : rows) std::printf(" %s |", row.c_str());
        std::printf("\n|---|");
        for (std::size_t i = 0; i < rows.size(); ++i) std::printf("---|");
        std::printf("\n");
        for (double t : kStartTransM)
          for (double rdeg : kStartRotDeg) {
            std::printf("| %s |", cellName(t * scale, rdeg).c_str());
            for (const auto& row : rows) {
              const auto& cells = figure[set][row];
              const auto it = cells.find(cellName(t, rdeg));
              if (it == cells.end())
                std::printf(" |");
              else
                std::printf(" %.0f |", it->second);
            }
            std::printf("\n");
          }
      }
    std::printf("\nwrote %s (%.0f s)\n", out.string().c_str(), total_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_basin: %s\n", e.what());
    return 2;
  }
  return 0;
}
