// bench_surface: BPA and Poisson on the same 1 M oriented points, peers side by side.
//   bench_surface [--points N] [--runs R] [--skip-peers] [--out FILE.json]
// Points: uniform samples of the Stanford bunny mesh (../shared/data), normals from the
// sampled face. BPA: ours vs Open3D 0.16 on the same PLY and radii; completeness is the
// share of input points within the smallest radius of each mesh (same code for both).
// Poisson depth 10: ours vs `colmap poisson_mesher`; accuracy is the distance from each
// mesh's vertices to the bunny surface, completeness the share of samples within one leaf.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "core/io/ply.hpp"
#include "core/surface/ball_pivoting.hpp"
#include "core/surface/mesh_cleanup.hpp"
#include "core/surface/mesh_distance.hpp"
#include "core/surface/poisson.hpp"

using namespace wl;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
// Process CPU seconds (all threads): on a shared, loaded machine the fairer figure.
double cpuNow() { return double(std::clock()) / CLOCKS_PER_SEC; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

PointCloud sampleMesh(const TriangleMesh& m, std::size_t n, unsigned seed) {
  std::vector<double> cum;
  double total = 0;
  for (const auto& f : m.faces) {
    total += 0.5 * double((m.vertices[f[1]] - m.vertices[f[0]])
                              .cross(m.vertices[f[2]] - m.vertices[f[0]])
                              .norm());
    cum.push_back(total);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  PointCloud c;
  c.reserve(n);
  c.normals.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t f =
        std::size_t(std::lower_bound(cum.begin(), cum.end(), u(rng) * total) - cum.begin());
    const auto& t = m.faces[std::min(f, m.faces.size() - 1)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3f p0 = m.vertices[t[0]], p1 = m.vertices[t[1]], p2 = m.vertices[t[2]];
    c.points.push_back(p0 + float(a) * (p1 - p0) + float(b) * (p2 - p0));
    c.normals.push_back((p1 - p0).cross(p2 - p0).normalized());
  }
  return c;
}

struct Accuracy {
  double mean_m = 0, p95_m = 0, completeness = 0;
};

Accuracy accuracy(const TriangleMesh& m, const TriangleMesh& truth, const PointCloud& samples,
                  double tol_m) {
  Accuracy a;
  auto d = MeshDistance(truth).distances(m.vertices);
  for (float x : d) a.mean_m += x;
  a.mean_m /= double(std::max<std::size_t>(1, d.size()));
  std::sort(d.begin(), d.end());
  a.p95_m = d.empty() ? 0 : d[d.size() * 95 / 100];
  a.completeness = shareWithin(samples.points, m, tol_m);
  return a;
}

int run(const std::string& cmd) {
  std::cerr << "+ " << cmd << "\n";
  return std::system(cmd.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_surface: ball pivoting and Poisson, ours vs Open3D and PoissonRecon"};
  std::size_t points = 1000000;
  int runs = 3, peer_runs = 1;
  bool skip_peers = false;
  std::string out = std::string(WATERLINE_SOURCE_DIR) + "/bench/results/surface.json";
  std::string work = (fs::temp_directory_path() / "waterline-bench-surface").string();
  app.add_option("--points", points);
  app.add_option("--runs", runs, "runs of our BPA (median)");
  app.add_option("--peer-runs", peer_runs, "runs of each peer (median)");
  app.add_flag("--skip-peers", skip_peers);
  bool skip_poisson = false;
  app.add_flag("--skip-poisson", skip_poisson,
               "BPA only; the Poisson section of an existing --out file is kept");
  bool reuse_open3d = false;
  app.add_flag("--reuse-open3d", reuse_open3d,
               "evaluate the Open3D mesh and timing left in --work by an earlier run");
  app.add_option("--out", out);
  app.add_option("--work", work, "scratch folder for the PLY files exchanged with the peers");
  CLI11_PARSE(app, argc, argv);
  fs::create_directories(work);
  fs::create_directories(fs::path(out).parent_path());

  const fs::path bunny =
      fs::path(WATERLINE_DATA_DIR) / "stanford_bunny/reconstruction/bun_zipper.ply";
  TriangleMesh truth = readPlyMesh(bunny);
  const PointCloud cloud = sampleMesh(truth, points, 42);
  const fs::path cloud_ply = fs::path(work) / "cloud.ply";
  writePlyCloud(cloud_ply, cloud);  // x y z nx ny nz, binary: what Open3D reads
  // colmap poisson_mesher validates x y z nx ny nz red green blue (its fused.ply layout).
  const fs::path colmap_ply = fs::path(work) / "cloud_colmap.ply";
  {
    std::ofstream f(colmap_ply, std::ios::binary);
    f << "ply\nformat binary_little_endian 1.0\nelement vertex " << cloud.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty "
         "float ny\n"
         "property float nz\nproperty uchar red\nproperty uchar green\nproperty uchar "
         "blue\nend_header\n";
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      f.write(reinterpret_cast<const char*>(cloud.points[i].data()), 12);
      f.write(reinterpret_cast<const char*>(cloud.normals[i].data()), 12);
      const unsigned char rgb[3] = {200, 200, 200};
      f.write(reinterpret_cast<const char*>(rgb), 3);
    }
  }
  const double spacing = estimateBallRadius(cloud, 1.0);
  const std::vector<double> radii{2 * spacing, 4 * spacing};
  nlohmann::json j;
  j["machine"] = {{"threads", std::thread::hardware_concurrency()}};
  j["input"] = {{"points", cloud.size()},
                {"source", "uniform samples of bun_zipper.ply"},
                {"mean_spacing_m", spacing}};

  // ---- Ball pivoting: ours and Open3D, runs interleaved (ours, Open3D, ours, ...) so
  // both see the same machine load; Open3D's call is timed inside Python (reading and
  // writing excluded). Open3D's BPA is single-threaded, ours uses all cores: the
  // headline ratio is wall / wall, the CPU ratio is reported beside it.
  {
    const fs::path script = fs::path(work) / "o3d_bpa.py",
                   o3d_mesh = fs::path(work) / "o3d_bpa.ply", res = fs::path(work) / "o3d_bpa.json";
    std::ofstream(script)
        << "import sys, time, json, open3d as o3d\n"
           "pcd = o3d.io.read_point_cloud(sys.argv[1])\n"
           "radii = [float(x) for x in sys.argv[4].split(',')]\n"
           "t0 = time.perf_counter(); c0 = time.process_time()\n"
           "m = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(pcd, "
           "o3d.utility.DoubleVector(radii))\n"
           "t = time.perf_counter() - t0; c = time.process_time() - c0\n"
           "o3d.io.write_triangle_mesh(sys.argv[2], m)\n"
           "json.dump({'wall_s': t, 'cpu_s': c, 'faces': len(m.triangles), 'version': "
           "o3d.__version__}, open(sys.argv[3], 'w'))\n";
    std::vector<double> times, cpu, o3d_times, o3d_cpu, loads;
    BallPivotingResult last;
    nlohmann::json info;
    bool o3d_ok = !skip_peers;
    if (o3d_ok && reuse_open3d && fs::exists(res) && fs::exists(o3d_mesh)) {
      info = nlohmann::json::parse(std::ifstream(res));
      o3d_times.push_back(info["wall_s"].get<double>());
      o3d_cpu.push_back(info["cpu_s"].get<double>());
    }
    const int o3d_runs = skip_peers || reuse_open3d ? 0 : peer_runs;
    for (int i = 0; i < std::max(runs, o3d_runs); ++i) {
      double load = 0;
      std::ifstream("/proc/loadavg") >> load;
      loads.push_back(load);
      if (i < runs) {
        const auto t0 = Clock::now();
        const double c0 = cpuNow();
        last = ballPivoting(cloud, BallPivotingParams{radii, 0, true}, Progress::null());
        times.push_back(since(t0));
        cpu.push_back(cpuNow() - c0);
        std::cerr << "ours BPA run " << i << ": " << times.back() << " s wall, " << cpu.back()
                  << " s CPU\n";
      }
      if (i < o3d_runs && o3d_ok) {
        std::ostringstream r;
        r << std::setprecision(17) << radii[0] << "," << radii[1];
        if (run("/usr/bin/python3 " + script.string() + " " + cloud_ply.string() + " " +
                o3d_mesh.string() + " " + res.string() + " " + r.str()) != 0) {
          o3d_ok = false;
          continue;
        }
        info = nlohmann::json::parse(std::ifstream(res));
        o3d_times.push_back(info["wall_s"].get<double>());
        o3d_cpu.push_back(info["cpu_s"].get<double>());
        std::cerr << "Open3D BPA run " << i << ": " << o3d_times.back() << " s wall, "
                  << o3d_cpu.back() << " s CPU\n";
      }
    }
    TriangleMesh m = last.mesh;
    const double completeness = shareWithin(cloud.points, m, radii.front());
    const MeshTopology topo = meshTopology(m);
    j["bpa"]["radii_m"] = radii;
    j["bpa"]["load_average_1min_per_round"] = loads;
    j["bpa"]["ours"] = {{"wall_s_median", median(times)},
                        {"wall_s", times},
                        {"cpu_s_median", median(cpu)},
                        {"cpu_s", cpu},
                        {"faces", m.faceCount()},
                        {"completeness", completeness},
                        {"parallel_s", last.parallel_s},
                        {"seam_s", last.seam_s},
                        {"seam_faces", last.seam_faces},
                        {"blocks", last.blocks},
                        {"non_manifold_edges", topo.non_manifold_edges},
                        {"boundary_edges", topo.boundary_edges}};
    std::cerr << "ours BPA: median " << median(times) << " s, completeness " << completeness
              << "\n";
    if (!o3d_times.empty()) {
      const TriangleMesh om = readPlyMesh(o3d_mesh);
      const double o3d_completeness = shareWithin(cloud.points, om, radii.front());
      const MeshTopology otopo = meshTopology(om);
      j["bpa"]["open3d"] = {{"wall_s_median", median(o3d_times)},
                            {"wall_s", o3d_times},
                            {"cpu_s_median", median(o3d_cpu)},
                            {"cpu_s", o3d_cpu},
                            {"faces", om.faceCount()},
                            {"completeness", o3d_completeness},
                            {"version", info["version"]},
                            {"non_manifold_edges", otopo.non_manifold_edges},
                            {"boundary_edges", otopo.boundary_edges}};
      j["bpa"]["speedup_vs_open3d"] = median(o3d_times) / median(times);
      j["bpa"]["speedup_basis"] =
          "median wall time of Open3D / median wall time of ours, runs interleaved in one process";
      j["bpa"]["cpu_ratio_open3d_over_ours"] = median(o3d_cpu) / median(cpu);
    }
  }

  // ---- Poisson depth 10: ours (PCL poisson4) and PoissonRecon (colmap).
  const int depth = 10;
  const double point_weight = 4.0;
  if (skip_poisson) {
    if (fs::exists(out)) {
      const nlohmann::json old = nlohmann::json::parse(std::ifstream(out), nullptr, false);
      if (old.is_object() && old.contains("poisson")) j["poisson"] = old["poisson"];
    }
  } else {
    PoissonParams p;
    p.depth = depth;
    p.point_weight = point_weight;
    p.density_trim_quantile = 0;  // bench/results/surface.json was measured without it
    std::vector<double> times, cpu;
    PoissonResult last;
    for (int i = 0; i < std::max(1, runs - 1); ++i) {
      const auto t0 = Clock::now();
      const double c0 = cpuNow();
      last = poissonReconstruct(cloud, p, Progress::null());
      times.push_back(since(t0));
      cpu.push_back(cpuNow() - c0);
      std::cerr << "ours Poisson run " << i << ": " << times.back() << " s\n";
    }
    const Accuracy a = accuracy(last.mesh, truth, cloud, last.leaf_size_m);
    j["poisson"]["depth"] = depth;
    j["poisson"]["point_weight"] = point_weight;
    j["poisson"]["leaf_size_m"] = last.leaf_size_m;
    j["poisson"]["ours"] = {{"wall_s_median", median(times)},
                            {"wall_s", times},
                            {"cpu_s_median", median(cpu)},
                            {"solve_s", last.solve_s},
                            {"trim_s", last.trim_s},
                            {"faces", last.mesh.faceCount()},
                            {"trimmed_vertices", last.trimmed_vertices},
                            {"accuracy_mean_m", a.mean_m},
                            {"accuracy_p95_m", a.p95_m},
                            {"completeness", a.completeness},
                            {"implementation", "pcl::Poisson (PCL 1.13 poisson4)"}};
    writePlyMesh(fs::path(work) / "ours_poisson.ply", last.mesh);
  }
  if (!skip_peers && !skip_poisson) {
    const fs::path mesh = fs::path(work) / "colmap_poisson.ply";
    std::vector<double> times, cpu;
    const fs::path tfile = fs::path(work) / "colmap.time";
    for (int i = 0; i < peer_runs; ++i) {
      const auto t0 = Clock::now();
      if (run("/usr/bin/time -f '%U %S' -o " + tfile.string() +
              " colmap poisson_mesher --input_path " + colmap_ply.string() + " --output_path " +
              mesh.string() + " --PoissonMeshing.depth " + std::to_string(depth) +
              " --PoissonMeshing.point_weight " + std::to_string(point_weight) +
              " --PoissonMeshing.trim 7 > " + (fs::path(work) / "colmap.log").string() + " 2>&1") !=
          0)
        break;
      times.push_back(since(t0));
      double user = 0, sys = 0;
      std::ifstream(tfile) >> user >> sys;
      cpu.push_back(user + sys);
      std::cerr << "colmap poisson_mesher run " << i << ": " << times.back() << " s\n";
    }
    if (!times.empty() && fs::exists(mesh)) {
      const TriangleMesh m = readPlyMesh(mesh);
      const Accuracy a = accuracy(m, truth, cloud, j["poisson"]["leaf_size_m"].get<double>());
      j["poisson"]["poissonrecon_colmap"] = {
          {"wall_s_median", median(times)},
          {"wall_s", times},
          {"cpu_s_median", median(cpu)},
          {"faces", m.faceCount()},
          {"accuracy_mean_m", a.mean_m},
          {"accuracy_p95_m", a.p95_m},
          {"completeness", a.completeness},
          {"note",
           "wall time of the process, PLY reading and writing included; --PoissonMeshing.trim 7 "
           "(Kazhdan: 7 suits depth 10; the default 10 trims most of a depth-10 mesh)"}};
      j["poisson"]["time_ratio_ours_over_poissonrecon"] =
          j["poisson"]["ours"]["wall_s_median"].get<double>() / median(times);
      j["poisson"]["cpu_ratio_ours_over_poissonrecon"] =
          j["poisson"]["ours"]["cpu_s_median"].get<double>() / median(cpu);
    }
  }
  double load = 0;
  std::ifstream("/proc/loadavg") >> load;
  j["machine"]["load_average_1min_at_end"] = load;
  std::ofstream(out) << j.dump(2) << "\n";
  std::cout << j.dump(2) << "\n";
  return 0;
}
