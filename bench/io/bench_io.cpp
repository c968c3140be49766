// bench_io [--points N] [--runs R] [--out FILE.json]
// Reads a generated N-point cloud (x y z intensity, float32) as binary PCD,
// binary_compressed PCD and binary little-endian PLY, with our readers and PCL's, each
// R times after one warm-up run (page cache warm for all), and reports the median.
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "core/common/version.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"

namespace fs = std::filesystem;

namespace {

struct Variant {
  std::string name, format, reader;
  fs::path file;
  std::function<std::size_t()> run;  // returns points read
};

double seconds(const std::function<std::size_t()>& f, std::size_t& points) {
  const auto t0 = std::chrono::steady_clock::now();
  points = f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Waterline I/O benchmark: our PCD/PLY readers vs PCL's"};
  std::size_t n = 1000000;
  int runs = 7;
  std::string out = std::string(WATERLINE_SOURCE_DIR) + "/bench/results/io.json";
  app.add_option("--points", n, "points in the generated cloud");
  app.add_option("--runs", runs, "timed runs per variant (median reported), >= 5 recommended");
  app.add_option("--out", out, "JSON result file");
  CLI11_PARSE(app, argc, argv);

  const fs::path dir =
      fs::temp_directory_path() / ("waterline-bench-io-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  wl::PointCloud cloud;
  std::mt19937 rng(42);
  std::normal_distribution<float> d(0.0f, 30.0f);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  cloud.points.resize(n);
  cloud.intensity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cloud.points[i] = Eigen::Vector3f(d(rng), d(rng), d(rng) * 0.1f);
    cloud.intensity[i] = u(rng);
  }
  const fs::path pcd_bin = dir / "cloud_binary.pcd", pcd_cmp = dir / "cloud_compressed.pcd",
                 ply_bin = dir / "cloud_binary.ply";
  wl::writePcd(pcd_bin, cloud, wl::PcdEncoding::Binary);
  wl::writePcd(pcd_cmp, cloud, wl::PcdEncoding::BinaryCompressed);
  wl::writePlyCloud(ply_bin, cloud);

  auto ours_pcd = [](fs::path f) { return [f] { return wl::readPcd(f).size(); }; };
  auto pcl_pcd = [](fs::path f) {
    return [f] {
      pcl::PointCloud<pcl::PointXYZI> c;
      if (pcl::io::loadPCDFile(f.string(), c) != 0)
        throw std::runtime_error("PCL failed on " + f.string());
      return static_cast<std::size_t>(c.size());
    };
  };
  auto pcl_pcd_blob = [](fs::path f) {  // PCL's raw reader without conversion to points
    return [f] {
      pcl::PCLPointCloud2 c;
      pcl::PCDReader r;
      if (r.read(f.string(), c) != 0) throw std::runtime_error("PCL failed on " + f.string());
      return static_cast<std::size_t>(c.width) * c.height;
    };
  };
  std::vector<Variant> variants = {
      {"waterline readPcd", "pcd binary", "waterline", pcd_bin, ours_pcd(pcd_bin)},
      {"pcl::io::loadPCDFile<PointXYZI>", "pcd binary", "pcl", pcd_bin, pcl_pcd(pcd_bin)},
      {"pcl::PCDReader::read (PCLPointCloud2)", "pcd binary", "pcl-blob", pcd_bin,
       pcl_pcd_blob(pcd_bin)},
      {"waterline readPcd", "pcd binary_compressed", "waterline", pcd_cmp, ours_pcd(pcd_cmp)},
      {"pcl::io::loadPCDFile<PointXYZI>", "pcd binary_compressed", "pcl", pcd_cmp,
       pcl_pcd(pcd_cmp)},
      {"waterline readPlyCloud", "ply binary_little_endian", "waterline", ply_bin,
       [ply_bin] { return wl::readPlyCloud(ply_bin).size(); }},
      {"pcl::io::loadPLYFile<PointXYZI>", "ply binary_little_endian", "pcl", ply_bin,
       [ply_bin] {
         pcl::PointCloud<pcl::PointXYZI> c;
         if (pcl::io::loadPLYFile(ply_bin.string(), c) != 0)
           throw std::runtime_error("PCL PLY failed");
         return static_cast<std::size_t>(c.size());
       }},
  };

  nlohmann::json results = nlohmann::json::array();
  std::map<std::string, double> median_of;  // "format/reader" -> s
  for (const auto& v : variants) {
    std::size_t pts = 0;
    seconds(v.run, pts);  // warm-up: page cache, allocator
    std::vector<double> t;
    for (int r = 0; r < runs; ++r) t.push_back(seconds(v.run, pts));
    std::sort(t.begin(), t.end());
    const double med = t[t.size() / 2];
    const double bytes = static_cast<double>(fs::file_size(v.file));
    median_of[v.format + "/" + v.reader] = med;
    results.push_back({{"name", v.name},
                       {"format", v.format},
                       {"reader", v.reader},
                       {"file_bytes", bytes},
                       {"points_read", pts},
                       {"median_s", med},
                       {"min_s", t.front()},
                       {"max_s", t.back()},
                       {"mb_per_s", bytes / med / 1e6},
                       {"mpoints_per_s", static_cast<double>(pts) / med / 1e6}});
    std::printf("%-26s %-40s %8.1f MB/s  %7.2f Mpts/s  median %.4f s (min %.4f, max %.4f)\n",
                v.format.c_str(), v.name.c_str(), bytes / med / 1e6,
                static_cast<double>(pts) / med / 1e6, med, t.front(), t.back());
  }
  nlohmann::json ratios;
  for (const char* f : {"pcd binary", "pcd binary_compressed", "ply binary_little_endian"})
    ratios[std::string(f) + ": pcl_time / waterline_time"] =
        median_of[std::string(f) + "/pcl"] / median_of[std::string(f) + "/waterline"];
  nlohmann::json j{{"benchmark", "io"},
                   {"waterline_version", wl::kVersion},
                   {"points", n},
                   {"runs", runs},
                   {"statistic", "median of runs after one warm-up run; page cache warm"},
                   {"results", results},
                   {"speedup", ratios}};
  std::cout << ratios.dump(2) << "\n";
  fs::remove_all(dir);
  if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
  std::ofstream(out) << j.dump(2) << "\n";
  std::cout << "wrote " << out << "\n";
  return 0;
}
