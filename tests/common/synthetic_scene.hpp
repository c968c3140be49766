#pragma once
// Synthetic structures with known geometry, and the sensors that sample them, for the
// tests and benchmarks that must not depend on core/sim (whose own scenes are the
// product's): one set of primitives (axis-aligned boxes, vertical cylinders, an optional
// ground plane), one ray caster, and three samplers:
// - sampleSurfaces / syntheticScan: random points on every surface, no occlusion, from a
//   sensor on a curved, rolling path (truePose) - the mapping and pipeline tests;
// - spinningScan: a spinning multi-beam LiDAR ray-cast from one pose, points in the sensor
//   frame - the registration tests and bench/registration;
// - makeSyntheticScans: a spinning scanner moving past a deck on pillars, points in the
//   map frame with each scan's origin, as the dense projection (Algorithm 2) gives them -
//   the occupancy tests and bench/occupancy.
// Every sampler is deterministic for its seed.
#include <Eigen/Geometry>
// Qt's `emit` keyword macro breaks TBB headers when QtTest came first.
#pragma push_macro("emit")
#undef emit
#include <tbb/parallel_for.h>
#pragma pop_macro("emit")

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/pcd.hpp"
#include "core/occupancy/occupancy_fusion.hpp"

namespace wl::test {

// ---------------------------------------------------------------------------------------
// Geometry

struct Box {  // axis-aligned
  Eigen::Vector3d lo, hi;
};
struct Cylinder {  // vertical
  Eigen::Vector2d centre;
  double radius, z_lo, z_hi;
};
struct Scene {
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::optional<double> ground_z;  // a horizontal plane that returns every downward ray
};

// Distance along the unit ray o + t d to its entry into b; -1 when it misses (or starts
// inside: t0 stays 0).
inline double rayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return -1;
      continue;
    }
    double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return -1;
  }
  return t0 > 1e-6 ? t0 : -1;
}

// Distance to the mantle of c (the near root of the circle's quadratic, inside its height);
// -1 when it misses.
inline double rayCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Cylinder& c) {
  const double ox = o.x() - c.centre.x(), oy = o.y() - c.centre.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12) return -1;
  const double b = 2 * (ox * d.x() + oy * d.y()), cc = ox * ox + oy * oy - c.radius * c.radius;
  const double disc = b * b - 4 * a * cc;
  if (disc < 0) return -1;
  const double t = (-b - std::sqrt(disc)) / (2 * a);
  if (t <= 1e-6) return -1;
  const double z = o.z() + t * d.z();
  return (z >= c.z_lo && z <= c.z_hi) ? t : -1;
}

// The nearest surface along the ray, or +inf.
inline double firstHit(const Scene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& b : s.boxes)
    if (const double t = rayBox(o, d, b); t > 0) best = std::min(best, t);
  for (const Cylinder& c : s.cylinders)
    if (const double t = rayCylinder(o, d, c); t > 0) best = std::min(best, t);
  if (s.ground_z && d.z() < -1e-9) best = std::min(best, (*s.ground_z - o.z()) / d.z());
  return best;
}

// ---------------------------------------------------------------------------------------
// Scenes

// A quay (the mapping tests): ground slab, a long wall, crates and eight pillars. Written
// in float, as the surface sampler computes.
inline Scene quayScene() {
  Scene s;
  auto box = [&](Eigen::Vector3f lo, Eigen::Vector3f hi) {
    s.boxes.push_back({lo.cast<double>(), hi.cast<double>()});
  };
  box({-20, -12, -0.4f}, {60, 12, -0.3f});  // ground slab
  box({-20, 10, -0.3f}, {60, 11, 3.0f});    // long wall
  box({5, -8, -0.3f}, {8, -5, 2.0f});       // crates
  box({20, -9, -0.3f}, {22, -3, 1.2f});
  box({35, -7, -0.3f}, {39, -4, 3.5f});
  box({-8, 2, -0.3f}, {-5, 6, 1.5f});
  box({48, 0, -0.3f}, {50, 9, 2.5f});
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector2f centre(-10.0f + 9.0f * i, 7.0f - 1.7f * (i % 3));
    s.cylinders.push_back({centre.cast<double>(), 0.3f, -0.3f, 4.0f});
  }
  return s;
}

// A jetty-like scene above the water line (z = 0; water returns nothing; the
// registration tests): a deck on two rows of piles, a quay wall with a building, sheds,
// crates, lamp posts, a moored barge and a mooring dolphin, so every direction is
// constrained.
inline Scene jettyScene() {
  Scene s;
  s.boxes.push_back({{-30, -3, 2.5}, {30, 3, 3.0}});   // deck
  s.boxes.push_back({{30, -25, 0}, {34, 25, 4}});      // quay wall
  s.boxes.push_back({{36, -10, 4}, {48, 6, 12}});      // building on the quay
  s.boxes.push_back({{-10, -2, 3.0}, {-4, 2, 5.5}});   // shed
  s.boxes.push_back({{8, -2.5, 3.0}, {10, -1, 4.0}});  // crates
  s.boxes.push_back({{14, 1, 3.0}, {15, 2.5, 4.5}});
  s.boxes.push_back({{-25, 10, 0}, {-12, 14, 1.8}});    // moored barge
  s.boxes.push_back({{-20, 11, 1.8}, {-17, 13, 4.0}});  // its wheelhouse
  s.boxes.push_back({{5, -18, 0}, {12, -14, 2.5}});     // mooring dolphin
  for (int i = -7; i <= 7; ++i)
    for (double y : {-2.5, 2.5}) s.cylinders.push_back({{4.0 * i, y}, 0.3, 0.0, 2.5});
  for (int i = -3; i <= 3; ++i) s.cylinders.push_back({{8.0 * i + 2, 2.8}, 0.1, 3.0, 7.0});
  return s;
}

// A corridor: long walls, floor and ceiling along x, nothing across it (degenerate in x).
inline Scene corridorScene() {
  Scene s;
  s.boxes.push_back({{-200, -2.2, -1}, {200, -2, 3}});
  s.boxes.push_back({{-200, 2, -1}, {200, 2.2, 3}});
  s.boxes.push_back({{-200, -2.2, -1.2}, {200, 2.2, -1}});
  s.boxes.push_back({{-200, -2.2, 3}, {200, 2.2, 3.2}});
  return s;
}

// A deck on pillars (the occupancy tests): a 30 m deck with a hut, two rows of pillars
// every 3 m, a quay wall at x = wall_x_m and a flat ground (beach / water surface
// stand-in) at z = -1.5 m.
inline Scene deckOnPillarsScene(double wall_x_m) {
  Scene s;
  s.boxes.push_back({{0, -2, 1.0}, {30, 2, 1.3}});                  // deck
  s.boxes.push_back({{12, -1.0, 1.3}, {14, 1.0, 3.0}});             // a hut on the deck
  s.boxes.push_back({{wall_x_m, -30, -3}, {wall_x_m + 1, 30, 6}});  // quay wall
  for (double x = 0; x <= 30.01; x += 3.0) {
    s.cylinders.push_back({{x, -1.8}, 0.2, -3.0, 1.0});
    s.cylinders.push_back({{x, 1.8}, 0.2, -3.0, 1.0});
  }
  s.ground_z = -1.5;
  return s;
}

// ---------------------------------------------------------------------------------------
// Surface sampling from a moving sensor (no occlusion)

// Random points on every surface of s (boxes and cylinder mantles), density ~ per_m2
// points per square metre (Poisson counts), in float.
inline std::vector<Eigen::Vector3f> sampleSurfaces(const Scene& s, std::mt19937& rng,
                                                   float per_m2) {
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Eigen::Vector3f> pts;
  auto face = [&](Eigen::Vector3f o, Eigen::Vector3f a, Eigen::Vector3f b) {
    const float area = a.cross(b).norm();
    std::poisson_distribution<int> pn(area * per_m2);
    const int n = pn(rng);
    for (int i = 0; i < n; ++i) pts.push_back(o + u(rng) * a + u(rng) * b);
  };
  for (const auto& bx : s.boxes) {
    const Eigen::Vector3f lo = bx.lo.cast<float>(), d = bx.hi.cast<float>() - lo;
    const Eigen::Vector3f X(d.x(), 0, 0), Y(0, d.y(), 0), Z(0, 0, d.z());
    face(lo, X, Y);
    face(lo + Z, X, Y);
    face(lo, X, Z);
    face(lo + Y, X, Z);
    face(lo, Y, Z);
    face(lo + X, Y, Z);
  }
  for (const auto& c : s.cylinders) {
    const float cx = float(c.centre.x()), cy = float(c.centre.y()), r = float(c.radius);
    const float z0 = float(c.z_lo), z1 = float(c.z_hi);
    const float area = 2 * 3.14159265f * r * (z1 - z0);
    std::poisson_distribution<int> pn(area * per_m2);
    const int n = pn(rng);
    for (int i = 0; i < n; ++i) {
      const float a = 6.2831853f * u(rng);
      pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a), z0 + (z1 - z0) * u(rng)});
    }
  }
  return pts;
}

// True sensor pose at time t: 1.2 m/s along a gentle curve, yaw turning, waves rolling
// and pitching the sensor by up to 4 degrees, 0.2 m heave.
inline Pose truePose(double t) {
  const double x = 1.2 * t, y = 2.0 * std::sin(0.08 * t), z = 1.0 + 0.2 * std::sin(1.3 * t);
  const double yaw = 10.0 * std::sin(0.05 * t), roll = 4.0 * std::sin(0.9 * t),
               pitch = 3.0 * std::sin(1.1 * t + 1);
  return poseFromXyzRpyDeg({x, y, z}, {roll, pitch, yaw});
}

// One scan at t: the scene's surfaces sampled afresh (so consecutive scans share no
// points), those within range, in the sensor frame at truePose(t), with range noise.
inline PointCloud syntheticScan(const Scene& scene, double t, unsigned seed, float per_m2 = 60.0f,
                                float range_m = 30.0f, float noise_m = 0.02f) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0, noise_m);
  const Pose to_sensor = truePose(t).inverse();
  PointCloud c;
  c.timestamp_s = t;
  for (const auto& w : sampleSurfaces(scene, rng, per_m2)) {
    Eigen::Vector3f p = (to_sensor * w.cast<double>()).cast<float>();
    const float r = p.norm();
    if (r > range_m || r < 0.5f) continue;
    p *= (r + noise(rng)) / r;
    c.points.push_back(p);
    c.intensity.push_back(0.5f);
  }
  return c;
}

// A near-empty "sky-looking" scan: a handful of spurious returns.
inline PointCloud skyScan(double t, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-20, 20);
  PointCloud c;
  c.timestamp_s = t;
  for (int i = 0; i < 30; ++i) {
    c.points.push_back({u(rng), u(rng), u(rng)});
    c.intensity.push_back(0.1f);
  }
  return c;
}

// Writes scans 0..n-1 of the quay at 10 Hz to dir/NNNNNN.pcd with timestamps.txt; scans
// listed in `sky` are near-empty. Returns the truth trajectory.
inline Trajectory writeSyntheticFolder(const std::filesystem::path& dir, int n,
                                       const std::vector<int>& sky = {}, float per_m2 = 60.0f) {
  std::filesystem::create_directories(dir);
  const Scene scene = quayScene();
  std::ofstream ts(dir / "timestamps.txt");
  Trajectory truth;
  for (int i = 0; i < n; ++i) {
    const double t = 0.1 * i;
    const bool is_sky = std::find(sky.begin(), sky.end(), i) != sky.end();
    const PointCloud c = is_sky ? skyScan(t, 1000 + i) : syntheticScan(scene, t, 1000 + i, per_m2);
    char name[32];
    std::snprintf(name, sizeof name, "%06d.pcd", i);
    writePcd(dir / name, c);
    ts << t << "\n";
    truth.push_back({t, truePose(t)});
  }
  return truth;
}

// ---------------------------------------------------------------------------------------
// A spinning LiDAR at one pose

struct SpinningLidar {
  int beams = 64;  // a 64-beam spinning LiDAR as in the seed paper (~115k rays a turn)
  double elevation_lo_deg = -16, elevation_hi_deg = 16;
  int azimuth_steps = 1800;  // 0.2 degrees
  double max_range_m = 80;
  double range_noise_m = 0.01;
};

// One revolution from sensor_to_world; points in the sensor frame, Gaussian range noise.
inline PointCloud spinningScan(const Scene& scene, const Pose& sensor_to_world,
                               const SpinningLidar& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, m.range_noise_m);
  PointCloud out;
  const Eigen::Vector3d o = sensor_to_world.translation();
  const Eigen::Matrix3d R = sensor_to_world.linear();
  for (int a = 0; a < m.azimuth_steps; ++a) {
    const double az = 2 * M_PI * a / m.azimuth_steps;
    for (int b = 0; b < m.beams; ++b) {
      const double el = (m.elevation_lo_deg +
                         (m.elevation_hi_deg - m.elevation_lo_deg) * b / std::max(1, m.beams - 1)) *
                        M_PI / 180.0;
      const Eigen::Vector3d ds(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el));
      const double best = firstHit(scene, o, R * ds);
      if (!(best < m.max_range_m)) continue;
      out.points.push_back(((best + noise(rng)) * ds).cast<float>());
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// A moving scanner's scans in the map frame, with their origins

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

inline std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
inline double uniform(std::uint64_t h) { return double(h >> 11) * 0x1.0p-53; }

}  // namespace synthetic_detail

// The deck on pillars scanned from opt.scans origins along the path; each ray's noise
// comes from a hash of (seed, ray index), so the set is the same in any thread order.
inline SyntheticScanSet makeSyntheticScans(const SyntheticScanOptions& opt) {
  using namespace synthetic_detail;
  const Scene scene = deckOnPillarsScene(opt.wall_x_m);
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
    const double best = firstHit(scene, o, d);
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
