#pragma once
// Synthetic LiDAR-like scans of a jetty-like structure for the occupancy tests and the
// fusion benchmark: a spinning multi-channel scanner moving past a deck on pillars, a
// quay wall far behind and a flat ground, ray-cast analytically (slabs, vertical
// cylinders, a plane), with deterministic range noise. Points are in the map frame and
// each scan's sensor origin is recorded, as the dense projection (Algorithm 2) gives them.
#include <Eigen/Core>
// Qt's `emit` keyword macro breaks TBB headers when QtTest came first.
#pragma push_macro("emit")
#undef emit
#include <tbb/parallel_for.h>
#pragma pop_macro("emit")

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/occupancy/occupancy_fusion.hpp"

namespace wl::test {

struct SyntheticScanSet {
  PointCloud dense;
  std::vector<ScanSpan> scans;
};

struct SyntheticScanOptions {
  int scans = 6;
  int channels = 32;             // elevation rows from -25 to +15 degrees
  int azimuth_steps = 900;       // columns per revolution
  double path_start_x_m = -4.0;  // the sensor moves along y = -7 m at z = 0.8 m
  double path_end_x_m = 30.0;
  double noise_m = 0.01;
  std::uint64_t seed = 1;
  double wall_x_m = 45.0;      // quay wall far behind the jetty (max-range tests)
  double max_return_m = 60.0;  // the scanner's own range: farther surfaces give nothing
};

namespace synthetic_detail {

inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
inline double uniform(std::uint64_t h) { return double(h >> 11) * 0x1.0p-53; }

struct Box {
  Eigen::Vector3d lo, hi;
};
struct Cylinder {
  double x, y, r, z0, z1;
};

inline double hitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < b.lo[i] || o[i] > b.hi[i]) return -1;
      continue;
    }
    double a = (b.lo[i] - o[i]) / d[i], c = (b.hi[i] - o[i]) / d[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return -1;
  }
  return t0 > 1e-6 ? t0 : -1;
}

inline double hitCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Cylinder& c) {
  const double ox = o.x() - c.x, oy = o.y() - c.y;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12) return -1;
  const double b = 2 * (ox * d.x() + oy * d.y()), cc = ox * ox + oy * oy - c.r * c.r;
  const double disc = b * b - 4 * a * cc;
  if (disc < 0) return -1;
  const double t = (-b - std::sqrt(disc)) / (2 * a);
  if (t <= 1e-6) return -1;
  const double z = o.z() + t * d.z();
  return (z >= c.z0 && z <= c.z1) ? t : -1;
}

}  // namespace synthetic_detail

inline SyntheticScanSet makeSyntheticScans(const SyntheticScanOptions& opt) {
  using namespace synthetic_detail;
  std::vector<Box> boxes = {
      {{0, -2, 1.0}, {30, 2, 1.3}},                          // deck
      {{12, -1.0, 1.3}, {14, 1.0, 3.0}},                     // a hut on the deck
      {{opt.wall_x_m, -30, -3}, {opt.wall_x_m + 1, 30, 6}},  // quay wall
  };
  std::vector<Cylinder> pillars;
  for (double x = 0; x <= 30.01; x += 3.0) {
    pillars.push_back({x, -1.8, 0.2, -3.0, 1.0});
    pillars.push_back({x, 1.8, 0.2, -3.0, 1.0});
  }
  const double ground_z = -1.5;  // a flat ground (beach / water surface stand-in)

  const std::size_t per_scan = std::size_t(opt.channels) * std::size_t(opt.azimuth_steps);
  SyntheticScanSet out;
  std::vector<Eigen::Vector3f> pts(per_scan * std::size_t(opt.scans));
  std::vector<std::uint8_t> valid(pts.size(), 0);
  std::vector<Eigen::Vector3d> origins(std::size_t(opt.scans));
  for (int s = 0; s < opt.scans; ++s) {
    const double f = opt.scans > 1 ? double(s) / (opt.scans - 1) : 0.0;
    origins[std::size_t(s)] = {opt.path_start_x_m + f * (opt.path_end_x_m - opt.path_start_x_m),
                               -7.0 + 0.5 * std::sin(3.0 * f), 0.8 + 0.1 * std::cos(5.0 * f)};
  }
  tbb::parallel_for(std::size_t{0}, pts.size(), [&](std::size_t i) {
    const std::size_t s = i / per_scan, j = i % per_scan;
    const int ch = int(j / std::size_t(opt.azimuth_steps)),
              az = int(j % std::size_t(opt.azimuth_steps));
    const std::uint64_t h = mix(opt.seed * 0x100000001B3ull + i);
    const double el = (-25.0 + 40.0 * ch / std::max(1, opt.channels - 1)) * M_PI / 180.0;
    const double yaw = (2 * M_PI * (az + 0.3 * uniform(h))) / opt.azimuth_steps + 0.01 * double(s);
    const Eigen::Vector3d d(std::cos(el) * std::cos(yaw), std::cos(el) * std::sin(yaw),
                            std::sin(el));
    const Eigen::Vector3d& o = origins[s];
    double best = std::numeric_limits<double>::infinity();
    for (const Box& b : boxes)
      if (double t = hitBox(o, d, b); t > 0) best = std::min(best, t);
    for (const Cylinder& c : pillars)
      if (double t = hitCylinder(o, d, c); t > 0) best = std::min(best, t);
    if (d.z() < -1e-9) best = std::min(best, (ground_z - o.z()) / d.z());
    if (!std::isfinite(best) || best > opt.max_return_m) return;  // no return
    // Noise: sum of two uniforms, triangular with standard deviation noise_m.
    const double n = (uniform(mix(h)) + uniform(mix(h + 1)) - 1.0) * opt.noise_m * std::sqrt(6.0);
    pts[i] = (o + d * (best + n)).cast<float>();
    valid[i] = 1;
  });
  for (int s = 0; s < opt.scans; ++s) {
    ScanSpan span;
    span.begin = out.dense.size();
    span.origin_m = origins[std::size_t(s)];
    for (std::size_t j = 0; j < per_scan; ++j) {
      const std::size_t i = std::size_t(s) * per_scan + j;
      if (valid[i]) out.dense.points.push_back(pts[i]);
    }
    span.count = out.dense.size() - span.begin;
    out.scans.push_back(span);
  }
  return out;
}

}  // namespace wl::test
