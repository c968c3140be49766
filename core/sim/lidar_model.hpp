#pragma once
// Velodyne HDL-64E S2 model (seed paper Sec. 3): 64 lasers over +2 .. -24.8 degrees
// (upper block of 32 at ~1/3 degree spacing, lower block of 32 at ~1/2 degree), a full
// 360 degree sweep per revolution, one scan per revolution expressed in the sensor
// frame at the revolution's start (motion within the 0.1 s sweep is ignored, as in
// the paper). Open water gives no return except sparse spurious ones; intensity
// follows the incidence angle and the surface reflectivity.
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/sim/ray_caster.hpp"

namespace wl::sim {

struct LidarSpec {
  std::string model = "Velodyne HDL-64E S2";
  int lasers = 64;
  int azimuth_steps = 4000;  // firings per revolution (~0.09 degree)
  double rate_hz = 10;
  double min_range_m = 1.0, max_range_m = 100.0;
  double range_noise_m = 0.02;         // 1 sigma
  double spurious_water_prob = 0.002;  // per ray that meets the water within ...
  double spurious_max_range_m = 30;
  bool packets = true;  // rtcIntersect16 per 16 lasers; false: rtcIntersect1 per ray
  // Laser elevations in the sensor frame, degrees, top to bottom.
  std::vector<double> elevationsDeg() const;
};

// Height above the water of a point x in the structure frame: normal.dot(x) + offset.
struct WaterPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;
  double height(const Eigen::Vector3d& x) const { return normal.dot(x) + offset; }
};

struct LidarScanStats {
  std::size_t rays = 0, returns = 0, spurious = 0;
};

// One revolution from the sensor pose T_structure_lidar. Points in the LiDAR frame,
// intensity in [0, 1]; point order: azimuth-major, lasers top to bottom. Noise depends
// only on (seed, scan_index, ray), never on thread scheduling. exact_hits (optional):
// the noise-free hit point on the structure mesh (structure frame) of every structure
// return in the cloud, in the cloud's order; spurious water returns have none.
PointCloud simulateLidarScan(const RayCaster& structure, const std::vector<float>& reflectivity,
                             const LidarSpec& spec, const Pose& T_structure_lidar,
                             const WaterPlane& water, std::uint64_t seed, std::uint64_t scan_index,
                             LidarScanStats* stats = nullptr,
                             std::vector<Eigen::Vector3f>* exact_hits = nullptr);

}  // namespace wl::sim
