// Our ICP side by side with pcl::IterativeClosestPoint and pcl::GeneralizedIterativeClosestPoint
// on identical inputs, the same correspondence bound and the same iteration cap: the
// Stanford bunny pairs (published poses), PCL's bun0/bun4 pair (no truth: residual only)
// and synthetic 64-beam LiDAR scans of a jetty sub-sampled at 0.18 and 0.30 m (known
// motion). Median wall time over --runs runs; rotation/translation error vs the truth.
//   bench_registration [--runs 5] [--out bench/results/registration.json] [--only substr]
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_grid.hpp"
#include "core/registration/voxel_map.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/registration/bunny_poses.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string name;
  PointCloud target, source;
  std::optional<Pose> truth;  // source -> target
  Pose initial = Pose::Identity();
  double bound_m = 1.0;
  int max_iterations = 50;
  double map_voxel_m = 1.0;
  int map_points = 20;
  double kernel_scale_m = 0.1;
};

struct RunOut {
  Pose transform = Pose::Identity();
  bool converged = false;
  int iterations = -1;
  double rmse_m = -1, goodness = -1;
};

using Clock = std::chrono::steady_clock;

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const PointCloud& c) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->reserve(c.size());
  for (const auto& p : c.points) out->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return out;
}

IcpParams paramsOf(const Case& c, IcpMetric m) {
  IcpParams p;
  p.max_correspondence_m = c.bound_m;
  p.max_iterations = c.max_iterations;
  p.metric = m;
  p.convergence_translation_m = 1e-4 * std::min(1.0, c.bound_m);  // bunny: 0.1 um scale
  p.overlap_distance_m = c.bound_m / 4;
  return p;
}

RunOut fromIcp(const IcpResult& r) {
  return {r.transform, r.converged, r.iterations, r.residual_rmse_m, r.goodness};
}

template <class PclReg>
RunOut runPcl(PclReg& reg, const Case& c) {
  reg.setInputSource(toPcl(c.source));
  reg.setInputTarget(toPcl(c.target));
  reg.setMaxCorrespondenceDistance(c.bound_m);
  reg.setMaximumIterations(c.max_iterations);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  reg.align(aligned, c.initial.matrix().cast<float>());
  RunOut o;
  o.transform.matrix() = reg.getFinalTransformation().template cast<double>();
  o.converged = reg.hasConverged();
  return o;
}

struct Variant {
  std::string name;
  int threads;  // 0 = all
  std::function<RunOut(const Case&)> run;
};

std::vector<Variant> variants() {
  auto ours_map = [](IcpMetric m) {
    return [m](const Case& c) {
      VoxelMap map(c.map_voxel_m, c.map_points);
      map.insert(c.target, Pose::Identity());
      return fromIcp(icp(map, c.source, c.initial, paramsOf(c, m)));
    };
  };
  auto ours_kd = [](IcpMetric m, RobustKernel k = RobustKernel::None) {
    return [m, k](const Case& c) {
      IcpParams p = paramsOf(c, m);
      p.kernel = k;
      p.kernel_scale_m = c.kernel_scale_m;
      return fromIcp(icp(c.target, c.source, c.initial, p));
    };
  };
  return {
      {"wl_p2point_voxelmap", 0, ours_map(IcpMetric::PointToPoint)},
      {"wl_p2point_voxelmap_1thread", 1, ours_map(IcpMetric::PointToPoint)},
      {"wl_p2plane_voxelmap", 0, ours_map(IcpMetric::PointToPlane)},
      {"wl_p2point_kdtree", 0, ours_kd(IcpMetric::PointToPoint)},
      {"wl_p2point_kdtree_1thread", 1, ours_kd(IcpMetric::PointToPoint)},
      {"wl_p2plane_kdtree", 0, ours_kd(IcpMetric::PointToPlane)},
      {"wl_p2plane_kdtree_cauchy", 0, ours_kd(IcpMetric::PointToPlane, RobustKernel::Cauchy)},
      {"wl_p2point_kdtree_cauchy", 0, ours_kd(IcpMetric::PointToPoint, RobustKernel::Cauchy)},
      {"wl_p2plane_kdtree_huber", 0, ours_kd(IcpMetric::PointToPlane, RobustKernel::Huber)},
      {"pcl_icp", 1,
       [](const Case& c) {
         pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> reg;
         const IcpParams p = paramsOf(c, IcpMetric::PointToPoint);
         reg.setTransformationEpsilon(p.convergence_translation_m * p.convergence_translation_m);
         reg.setTransformationRotationEpsilon(std::cos(p.convergence_rotation_deg * M_PI / 180));
         return runPcl(reg, c);
       }},
      {"pcl_gicp", 1,
       [](const Case& c) {
         pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> reg;
         const IcpParams p = paramsOf(c, IcpMetric::PointToPoint);
         reg.setTransformationEpsilon(p.convergence_translation_m * p.convergence_translation_m);
         reg.setRotationEpsilon(p.convergence_rotation_deg * M_PI / 180);
         return runPcl(reg, c);
       }},
  };
}

std::vector<Case> bunnyCases(const fs::path& data) {
  std::vector<Case> out;
  const fs::path dir = data / "stanford_bunny" / "data";
  if (!fs::exists(dir / "bun.conf")) return out;
  const auto poses = bunny::readBunConf(dir / "bun.conf");
  const std::pair<const char*, const char*> pairs[] = {
      {"bun000.ply", "bun045.ply"}, {"bun000.ply", "bun315.ply"}, {"bun180.ply", "bun270.ply"}};
  for (const auto& [t, s] : pairs) {
    Case c;
    c.name = std::string("bunny ") + s + " -> " + t;
    c.target = readPlyCloud(dir / t);
    c.source = readPlyCloud(dir / s);
    c.truth = poses.at(t).inverse() * poses.at(s);
    // Start 3 degrees and 5 mm off the published pose.
    c.initial = *c.truth * poseFromXyzRpyDeg({0.003, -0.002, 0.003}, {1.5, -2.0, 1.5});
    c.bound_m = 0.01;
    c.max_iterations = 50;
    c.map_voxel_m = 0.005;
    c.map_points = 64;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Case> pclPairCase(const fs::path& data) {
  const fs::path a = data / "pcl_testdata" / "bun0.pcd", b = data / "pcl_testdata" / "bun4.pcd";
  if (!fs::exists(a) || !fs::exists(b)) return {};
  Case c;
  c.name = "pcl bun4 -> bun0 (no truth)";
  c.target = readPcd(a);
  c.source = readPcd(b);
  c.target.normals.clear();
  c.bound_m = 0.05;
  c.max_iterations = 50;
  c.map_voxel_m = 0.05;
  return {c};
}

std::vector<Case> lidarCases() {
  std::vector<Case> out;
  const test::Scene scene = test::jettyScene();
  const test::SpinningLidar lidar;
  const Pose p1 = poseFromXyzRpyDeg({-3, 7, 3.5}, {1.0, -0.5, 20});
  const std::pair<const char*, Pose> motions[] = {
      {"0.3 m 5 deg", poseFromXyzRpyDeg({0.25, 0.15, 0.08}, {0.8, 0.6, 5})},
      {"1.0 m 3 deg", poseFromXyzRpyDeg({0.95, -0.2, 0.1}, {-1.0, 0.5, 3})}};
  for (double cell : {0.18, 0.30}) {
    unsigned seed = 10;
    for (const auto& [label, delta] : motions) {
      Case c;
      c.name = "jetty lidar s=" + std::to_string(cell).substr(0, 4) + " m, " + label;
      c.target = voxelDownsample(test::spinningScan(scene, p1, lidar, seed++), cell);
      c.source = voxelDownsample(test::spinningScan(scene, p1 * delta, lidar, seed++), cell);
      c.truth = delta;
      c.bound_m = 1.5;
      c.max_iterations = 50;
      c.map_voxel_m = 1.5;
      c.map_points = 20;
      out.push_back(std::move(c));
    }
  }
  return out;
}

// Algorithm 1's loop on a synthetic jetty pass: n scans 1 s apart (0.5 m/s, turning
// 1 degree/s, wave roll/pitch), each sub-sampled at cell_m, registered to the bounded
// voxel map (point-to-plane, Cauchy), inserted, far voxels dropped. Times the ICP only.
nlohmann::json sequenceRun(int n, double cell_m) {
  const test::Scene scene = test::jettyScene();
  const test::SpinningLidar lidar;
  std::vector<Pose> truth;
  std::vector<PointCloud> scans;
  for (int i = 0; i < n; ++i) {
    const double t = i;
    truth.push_back(poseFromXyzRpyDeg({-20 + 0.5 * t, 8 - 0.05 * t, 3.5 + 0.05 * std::sin(t)},
                                      {1.5 * std::sin(0.7 * t), 1.0 * std::cos(0.5 * t), 10 + t}));
    scans.push_back(
        voxelDownsample(test::spinningScan(scene, truth.back(), lidar, 100u + i), cell_m));
  }
  VoxelMap map(0.6, 20);
  IcpParams p;
  p.metric = IcpMetric::PointToPlane;
  p.kernel = RobustKernel::Cauchy;
  p.kernel_scale_m = cell_m / 2;
  p.max_correspondence_m = 1.0;
  p.max_iterations = 30;
  p.convergence_translation_m = 1e-3;
  p.convergence_rotation_deg = 1e-2;
  Pose pose = truth[0];  // the map frame is the first scan's true frame
  Pose prev = pose, prev2 = pose;
  map.insert(scans[0], pose);
  std::vector<double> times;
  double total_s = 0, max_err_m = 0;
  std::size_t pts = 0;
  for (int i = 1; i < n; ++i) {
    const Pose guess = prev * (prev2.inverse() * prev);  // constant velocity
    const auto t0 = Clock::now();
    const IcpResult r = icp(map, scans[i], guess, p);
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    times.push_back(dt);
    total_s += dt;
    pts += scans[i].size();
    pose = r.transform;
    map.insert(scans[i], pose);
    map.removeFarFrom(pose.translation(), 60.0);
    prev2 = prev;
    prev = pose;
    max_err_m = std::max(max_err_m, (pose.translation() - truth[i].translation()).norm());
  }
  std::sort(times.begin(), times.end());
  std::printf(
      "\n== sequence: %d scans at s=%.2f m, %.0f points/scan: ICP median %.2f ms, total %.3f s, "
      "max position error %.3f m, map %zu points\n",
      n, cell_m, double(pts) / (n - 1), times[times.size() / 2] * 1e3, total_s, max_err_m,
      map.size());
  return {{"scans", n},
          {"cell_m", cell_m},
          {"points_per_scan", double(pts) / (n - 1)},
          {"icp_median_s", times[times.size() / 2]},
          {"icp_total_s", total_s},
          {"max_position_error_m", max_err_m},
          {"map_points", map.size()}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Waterline registration benchmark: our ICP vs PCL ICP and GICP");
  int runs = 5;
  std::string out_path = "bench/results/registration.json", only;
  fs::path data = WATERLINE_DATA_DIR;
  app.add_option("--runs", runs, "timed runs per variant (median reported)")
      ->check(CLI::PositiveNumber);
  app.add_option("--out", out_path, "JSON result file");
  app.add_option("--only", only, "run only cases whose name contains this");
  app.add_option("--data", data, "the shared data folder");
  int sequence = 40;
  app.add_option("--sequence", sequence, "scans in the Algorithm-1 loop timing (0: skip)");
  CLI11_PARSE(app, argc, argv);

  std::vector<Case> cases = bunnyCases(data);
  for (auto& c : pclPairCase(data)) cases.push_back(std::move(c));
  for (auto& c : lidarCases()) cases.push_back(std::move(c));

  nlohmann::json j;
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["runs"] = runs;
  for (const Case& c : cases) {
    if (!only.empty() && c.name.find(only) == std::string::npos) continue;
    nlohmann::json jc{{"name", c.name},
                      {"target_points", c.target.size()},
                      {"source_points", c.source.size()},
                      {"bound_m", c.bound_m},
                      {"max_iterations", c.max_iterations}};
    std::printf("\n== %s (target %zu, source %zu points, bound %.3f m, cap %d)\n", c.name.c_str(),
                c.target.size(), c.source.size(), c.bound_m, c.max_iterations);
    for (const Variant& v : variants()) {
      std::optional<tbb::global_control> gc;
      if (v.threads > 0) gc.emplace(tbb::global_control::max_allowed_parallelism, v.threads);
      std::vector<double> times;
      RunOut o;
      for (int r = 0; r < runs; ++r) {
        const auto t0 = Clock::now();
        o = v.run(c);
        times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      }
      std::sort(times.begin(), times.end());
      const double median = times[times.size() / 2];
      // Residual and goodness of every variant's result measured identically.
      IcpParams sp = paramsOf(c, IcpMetric::PointToPoint);
      sp.max_iterations = 1;
      const IcpResult s = icp(c.target, c.source, o.transform, sp);
      nlohmann::json jr{{"variant", v.name},           {"threads", v.threads == 0 ? "all" : "1"},
                        {"median_s", median},          {"runs_s", times},
                        {"converged", o.converged},    {"iterations", o.iterations},
                        {"rmse_m", s.residual_rmse_m}, {"goodness", s.goodness}};
      double re = -1, te = -1;
      if (c.truth) {
        re = rotationAngleDeg((c.truth->inverse() * o.transform).linear());
        te = (c.truth->translation() - o.transform.translation()).norm();
        jr["rotation_error_deg"] = re;
        jr["translation_error_m"] = te;
      }
      std::printf(
          "  %-28s %9.2f ms  conv=%d it=%3d  rot_err=%8.4f deg  trans_err=%9.5f m  rmse=%.5f m\n",
          v.name.c_str(), median * 1e3, int(o.converged), o.iterations, re, te, s.residual_rmse_m);
      jc["results"].push_back(jr);
    }
    j["cases"].push_back(jc);
  }
  if (sequence > 2)
    for (double cell : {0.30, 0.18}) j["sequence"].push_back(sequenceRun(sequence, cell));
  const fs::path out(out_path);
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  const fs::path tmp = out.string() + ".tmp";
  std::ofstream(tmp) << j.dump(2) << "\n";
  fs::rename(tmp, out);
  std::printf("\nwrote %s\n", out.string().c_str());
  return 0;
}
