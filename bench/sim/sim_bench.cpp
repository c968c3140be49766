// sim_bench [--scans N] [--out FILE.json]: LiDAR ray casting throughput on the jetty
// scene, peers side by side in one run: Embree rtcIntersect16 packets (the simulator's
// default) and rtcIntersect1 single rays, same poses, same rays. Reports the median of
// the per-scan rays per second and their ratio.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/sim/lidar_model.hpp"
#include "core/sim/ray_caster.hpp"
#include "core/sim/scene.hpp"
#include "core/sim/simulator.hpp"

using namespace wl;
using namespace wl::sim;

int main(int argc, char** argv) {
  int scans = 20;
  std::string out = "sim_bench.json";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--scans") scans = std::stoi(argv[i + 1]);
    if (a == "--out") out = argv[i + 1];
  }
  Rng rng(1);
  const Scene scene = makeScene("jetty", rng, 0.0);
  const RayCaster rc(scene.mesh);
  const Pose mount = Rig::standard().T_vehicle_lidar;
  nlohmann::json result;
  result["scene"] = "jetty";
  result["faces"] = scene.mesh.faces.size();
  result["scans"] = scans;
  double medians[2] = {0, 0};
  for (int variant = 0; variant < 2; ++variant) {
    LidarSpec spec;
    spec.packets = variant == 0;
    std::vector<double> rate;
    std::size_t points = 0;
    for (int k = 0; k < scans; ++k) {
      // Poses along the close pass, rolling a little.
      const Pose T =
          poseFromXyzRpyDeg({-18.0 + 2.0 * k, 7.0, 0.0}, {4.0 * std::sin(k), 2.0, 0.0}) * mount;
      WaterPlane water;
      LidarScanStats st;
      const auto t0 = std::chrono::steady_clock::now();
      simulateLidarScan(rc, scene.reflectivity, spec, T, water, 1, k, &st);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rate.push_back(st.rays / s);
      points += st.returns;
    }
    std::sort(rate.begin(), rate.end());
    medians[variant] = rate[rate.size() / 2];
    const char* name = variant == 0 ? "embree_rtcIntersect16" : "embree_rtcIntersect1";
    result["peers"][name] = {{"median_rays_per_s", medians[variant]},
                             {"points_per_scan_mean", static_cast<double>(points) / scans}};
    std::printf("%-24s median %.2f M rays/s\n", name, medians[variant] / 1e6);
  }
  result["ratio_packet16_over_single"] = medians[0] / medians[1];
  std::ofstream(out) << result.dump(2) << "\n";
  std::printf("ratio %.2f, written %s\n", medians[0] / medians[1], out.c_str());
  return 0;
}
