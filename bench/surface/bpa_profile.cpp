// bpa_profile: ball pivoting alone on an oriented PLY cloud (e.g. the cloud.ply that
// bench_surface leaves in its --work folder), for profiling with perf.
//   bpa_profile CLOUD.ply [--runs R] [--radius-factors 2,4] [--serial]
#include <CLI/CLI.hpp>
#include <chrono>
#include <ctime>
#include <iostream>

#include "core/io/ply.hpp"
#include "core/surface/ball_pivoting.hpp"
#include "core/surface/point_grid.hpp"

using namespace wl;

int main(int argc, char** argv) {
  CLI::App app{"bpa_profile: ball pivoting alone, for profiling"};
  std::string path;
  int runs = 1;
  std::vector<double> factors{2, 4};
  bool serial = false;
  app.add_option("cloud", path)->required();
  app.add_option("--runs", runs);
  app.add_option("--radius-factors", factors, "radii as multiples of the mean spacing")
      ->delimiter(',');
  app.add_flag("--serial", serial);
  CLI11_PARSE(app, argc, argv);
  const PointCloud cloud = readPlyCloud(path);
  const double spacing = estimateBallRadius(cloud, 1.0);
  std::vector<double> radii;
  for (double f : factors) radii.push_back(f * spacing);
  for (double r : radii) {  // the neighbour grid alone (built once per radius inside ballPivoting)
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = double(std::clock()) / CLOCKS_PER_SEC;
    const surface::PointGrid grid(cloud.points, float(2 * r), 32, cloud.normals);
    std::cout << "grid r = " << r << ": " << grid.blockCount() << " blocks, wall "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
              << " s, cpu " << double(std::clock()) / CLOCKS_PER_SEC - c0 << " s\n";
  }
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = double(std::clock()) / CLOCKS_PER_SEC;
    const BallPivotingResult r =
        ballPivoting(cloud, BallPivotingParams{radii, 0, !serial}, Progress::null());
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = double(std::clock()) / CLOCKS_PER_SEC - c0;
    std::cout << "run " << i << ": wall " << wall << " s, cpu " << cpu << " s, parallel "
              << r.parallel_s << " s, seam " << r.seam_s << " s, faces " << r.mesh.faceCount()
              << ", seam faces " << r.seam_faces << ", boundary edges " << r.boundary_edges
              << ", used " << r.used_points << ", seeds " << r.seeds << ", blocks " << r.blocks
              << "\n";
  }
  return 0;
}
