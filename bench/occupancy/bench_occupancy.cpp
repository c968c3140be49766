// Fusion benchmark: N points at voxel v, our OccupancyFusion against
// OctoMap 1.9.7's own single-threaded OcTree::insertPointCloud on the same scans, in the
// same run, median of --runs; the two trees must be identical (OcTree::operator==, which
// compares structure and every value) and their occupied voxel sets equal.
//   bench_occupancy [--points 10000000] [--scans 50] [--voxel 0.08] [--max-range 30]
//                   [--runs 3] [--threads N] [--out bench/results/occupancy.json]
#include <octomap/OcTree.h>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/occupancy/occupancy_export.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "tests/common/synthetic_scene.hpp"

namespace {

double rssMb() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return double(pages_resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Samples the resident set every 5 ms while a variant runs: its peak above the baseline.
class PeakRss {
 public:
  PeakRss()
      : base_(rssMb()), peak_(base_), thread_([this] {
          while (!stop_) {
            peak_ = std::max(peak_.load(), rssMb());
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
          }
        }) {}
  double stop() {
    stop_ = true;
    thread_.join();
    return std::max(peak_.load(), rssMb()) - base_;
  }

 private:
  double base_;
  std::atomic<double> peak_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// CPU seconds (user + system, all threads) used by this process so far: with the machine
// shared, wall times depend on the load, CPU times much less.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

std::vector<double> loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::vector<double> l(3, 0.0);
  in >> l[0] >> l[1] >> l[2];
  return l;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  CLI::App app("OctoMap fusion benchmark: Waterline's parallel fusion vs OcTree::insertPointCloud");
  std::size_t points = 10'000'000;
  int scans = 50, runs = 3, threads = 0;
  double voxel = 0.08, max_range = 30.0;
  std::string out_path = "bench/results/occupancy.json";
  app.add_option("--points", points, "total points (approximately)");
  app.add_option("--scans", scans, "scans (sensor origins along the path)");
  app.add_option("--voxel", voxel, "voxel size in metres");
  app.add_option("--max-range", max_range, "max range in metres (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--runs", runs, "runs per variant (median reported)");
  app.add_option("--threads", threads, "TBB threads (0: all cores)");
  app.add_option("--out", out_path, "JSON result file");
  CLI11_PARSE(app, argc, argv);
  const int cores = threads > 0 ? threads : tbb::info::default_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(cores));

  // Scans: a 64-channel scanner; azimuth resolution chosen from a probe scan's hit rate.
  wl::test::SyntheticScanOptions opt;
  opt.scans = 1;
  opt.channels = 64;
  opt.azimuth_steps = 1000;
  const double hit_rate = double(wl::test::makeSyntheticScans(opt).dense.size()) / 64000.0;
  opt.scans = scans;
  opt.azimuth_steps = int(std::ceil(double(points) / (scans * 64.0 * hit_rate)));
  const auto set = wl::test::makeSyntheticScans(opt);
  std::printf(
      "input: %zu points in %d scans (%d x %d rays, hit rate %.2f), voxel %.3f m, "
      "max range %.1f m, %d threads\n",
      set.dense.size(), scans, opt.channels, opt.azimuth_steps, hit_rate, voxel, max_range, cores);

  wl::OccupancyParams params;
  params.voxel_size_m = voxel;
  params.max_range_m = max_range;
  params.prob_miss = 0.4;  // OctoMap's own, as bench/results/occupancy.json was measured

  nlohmann::json j;
  j["benchmark"] = "occupancy_fusion";
  j["input"] = {{"points", set.dense.size()},
                {"scans", scans},
                {"voxel_m", voxel},
                {"max_range_m", max_range},
                {"generator", "synthetic jetty, 64-channel scanner"}};
  j["threads"] = cores;
  j["runs"] = runs;
  j["load_average_start"] = loadAverage();

  std::vector<double> ours_s, ref_s, ours_keys_s, ours_update_s, ours_rss, ref_rss, ours_cpu,
      ref_cpu;
  std::unique_ptr<octomap::OcTree> ours_tree, ref_tree;
  wl::OccupancyFusionStats stats;
  for (int r = 0; r < runs; ++r) {
    {  // peers alternate so that machine load affects both alike
      ours_tree.reset();
      PeakRss rss;
      const double c0 = cpuSeconds();
      const auto t0 = std::chrono::steady_clock::now();
      auto res = wl::fuseOccupancy(set.dense, set.scans, params);
      ours_s.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      ours_cpu.push_back(cpuSeconds() - c0);
      ours_rss.push_back(rss.stop());
      stats = res.stats;
      ours_keys_s.push_back(stats.keys_s);
      ours_update_s.push_back(stats.update_s);
      ours_tree = std::move(res.tree);
    }
    {
      ref_tree.reset();
      PeakRss rss;
      const double c0 = cpuSeconds();
      const auto t0 = std::chrono::steady_clock::now();
      ref_tree = wl::fuseOccupancyWithOctomap(set.dense, set.scans, params);
      ref_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      ref_cpu.push_back(cpuSeconds() - c0);
      ref_rss.push_back(rss.stop());
    }
    std::printf(
        "run %d: waterline %.2f s (keys %.2f, update %.2f; CPU %.1f s), octomap %.2f s (CPU %.1f "
        "s)\n",
        r + 1, ours_s.back(), ours_keys_s.back(), ours_update_s.back(), ours_cpu.back(),
        ref_s.back(), ref_cpu.back());
    std::fflush(stdout);
  }
  const bool identical = *ours_tree == *ref_tree;
  const auto occ_ours = wl::occupiedCentres(*ours_tree, params.occupied_threshold);
  const auto occ_ref = wl::occupiedCentres(*ref_tree, params.occupied_threshold);
  bool same_occupied = occ_ours.centres.size() == occ_ref.centres.size();
  for (std::size_t i = 0; same_occupied && i < occ_ours.centres.size(); ++i)
    same_occupied = occ_ours.centres.points[i] == occ_ref.centres.points[i] &&
                    occ_ours.probability[i] == occ_ref.probability[i];

  auto variant = [](const std::vector<double>& s, const std::vector<double>& rss,
                    const octomap::OcTree& t) {
    return nlohmann::json{{"median_s", median(s)},
                          {"runs_s", s},
                          {"peak_rss_delta_mb", *std::max_element(rss.begin(), rss.end())},
                          {"tree_nodes", t.size()},
                          {"tree_memory_mb", double(t.memoryUsage()) / (1024.0 * 1024.0)}};
  };
  j["variants"]["waterline_fusion"] = variant(ours_s, ours_rss, *ours_tree);
  j["variants"]["waterline_fusion"]["keys_median_s"] = median(ours_keys_s);
  j["variants"]["waterline_fusion"]["update_median_s"] = median(ours_update_s);
  j["variants"]["octomap_insertPointCloud"] = variant(ref_s, ref_rss, *ref_tree);
  j["variants"]["waterline_fusion"]["cpu_median_s"] = median(ours_cpu);
  j["variants"]["octomap_insertPointCloud"]["cpu_median_s"] = median(ref_cpu);
  j["speedup"] = median(ref_s) / median(ours_s);
  // OctoMap runs on one core: its CPU time is its wall time on an idle machine. Ours on an
  // idle machine takes at least its CPU time / threads.
  j["speedup_cpu_bound"] = median(ref_cpu) / (median(ours_cpu) / cores);
  j["cpu_ratio"] = median(ref_cpu) / median(ours_cpu);  // total CPU: OctoMap / ours
  j["load_average_end"] = loadAverage();
  j["identical_tree"] = identical;
  j["identical_occupied_set"] = same_occupied;
  j["occupied_voxels"] = occ_ours.centres.size();
  j["ray_voxels"] = stats.ray_voxels;
  j["free_updates"] = stats.free_updates;
  j["occupied_updates"] = stats.occupied_updates;
  j["clipped_rays"] = stats.clipped_rays;

  std::printf(
      "median: waterline %.2f s, octomap %.2f s, speedup %.2fx, identical tree %s, "
      "occupied voxels %zu (%s)\n",
      median(ours_s), median(ref_s), median(ref_s) / median(ours_s), identical ? "yes" : "NO",
      occ_ours.centres.size(), same_occupied ? "same" : "DIFFERENT");
  std::filesystem::path out(out_path);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  std::ofstream(out) << j.dump(2) << "\n";
  std::printf("wrote %s\n", out.string().c_str());
  return identical && same_occupied ? 0 : 1;
}
