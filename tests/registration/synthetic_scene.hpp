#pragma once
// Synthetic structured scenes sampled like a spinning LiDAR, shared by the registration
// tests and bench/registration. Analytic primitives (axis-aligned boxes, vertical
// cylinders) are ray-cast from a sensor pose, so the true pose of every scan is known.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"

namespace wl::synth {

struct Box {
  Eigen::Vector3d lo, hi;
};
struct Cylinder {  // vertical
  Eigen::Vector2d centre;
  double radius, z_lo, z_hi;
};
struct Scene {
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
};

// A jetty-like scene above the water line (z = 0; water returns nothing): a deck on two
// rows of piles, a quay wall with a building, sheds, crates, lamp posts, a moored barge
// and a mooring dolphin, so every direction is constrained.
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

struct LidarModel {
  int beams = 64;  // a 64-beam spinning LiDAR as in the seed paper (~115k rays a turn)
  double elevation_lo_deg = -16, elevation_hi_deg = 16;
  int azimuth_steps = 1800;  // 0.2 degrees
  double max_range_m = 80;
  double range_noise_m = 0.01;
};

// One revolution from sensor_to_world; points in the sensor frame.
inline PointCloud scan(const Scene& scene, const Pose& sensor_to_world, const LidarModel& m,
                       unsigned seed) {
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
      const Eigen::Vector3d dw = R * ds;
      double best = m.max_range_m;
      for (const Box& bx : scene.boxes) {
        const double t = rayBox(o, dw, bx);
        if (t > 0 && t < best) best = t;
      }
      for (const Cylinder& c : scene.cylinders) {
        const double t = rayCylinder(o, dw, c);
        if (t > 0 && t < best) best = t;
      }
      if (best >= m.max_range_m) continue;
      out.points.push_back(((best + noise(rng)) * ds).cast<float>());
    }
  }
  return out;
}

}  // namespace wl::synth
