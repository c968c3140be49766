#pragma once
// A synthetic structure sampled from known poses, for registration tests that must not
// depend on the simulator: a quay-like scene (ground, walls, boxes, pillars) whose
// surfaces are sampled afresh for every scan (so consecutive scans share no points),
// seen from a sensor moving along a curved path with roll/pitch waves, 2 cm range noise.
// No occlusion is modelled: every surface point within range is returned.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/pcd.hpp"

namespace wl::test {

struct Box {
  Eigen::Vector3f lo, hi;
};
struct Pillar {
  Eigen::Vector2f centre;
  float radius, z0, z1;
};

struct SyntheticScene {
  std::vector<Box> boxes;
  std::vector<Pillar> pillars;

  static SyntheticScene quay() {
    SyntheticScene s;
    s.boxes.push_back({{-20, -12, -0.4f}, {60, 12, -0.3f}});  // ground slab
    s.boxes.push_back({{-20, 10, -0.3f}, {60, 11, 3.0f}});    // long wall
    s.boxes.push_back({{5, -8, -0.3f}, {8, -5, 2.0f}});       // crates
    s.boxes.push_back({{20, -9, -0.3f}, {22, -3, 1.2f}});
    s.boxes.push_back({{35, -7, -0.3f}, {39, -4, 3.5f}});
    s.boxes.push_back({{-8, 2, -0.3f}, {-5, 6, 1.5f}});
    s.boxes.push_back({{48, 0, -0.3f}, {50, 9, 2.5f}});
    for (int i = 0; i < 8; ++i)
      s.pillars.push_back({{-10.0f + 9.0f * i, 7.0f - 1.7f * (i % 3)}, 0.3f, -0.3f, 4.0f});
    return s;
  }

  // Random points on every surface, density ~ per_m2 points per square metre.
  std::vector<Eigen::Vector3f> sample(std::mt19937& rng, float per_m2) const {
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<Eigen::Vector3f> pts;
    auto face = [&](Eigen::Vector3f o, Eigen::Vector3f a, Eigen::Vector3f b) {
      const float area = a.cross(b).norm();
      std::poisson_distribution<int> pn(area * per_m2);
      const int n = pn(rng);
      for (int i = 0; i < n; ++i) pts.push_back(o + u(rng) * a + u(rng) * b);
    };
    for (const auto& bx : boxes) {
      const Eigen::Vector3f d = bx.hi - bx.lo;
      const Eigen::Vector3f X(d.x(), 0, 0), Y(0, d.y(), 0), Z(0, 0, d.z());
      face(bx.lo, X, Y);
      face(bx.lo + Z, X, Y);
      face(bx.lo, X, Z);
      face(bx.lo + Y, X, Z);
      face(bx.lo, Y, Z);
      face(bx.lo + X, Y, Z);
    }
    for (const auto& p : pillars) {
      const float area = 2 * 3.14159265f * p.radius * (p.z1 - p.z0);
      std::poisson_distribution<int> pn(area * per_m2);
      const int n = pn(rng);
      for (int i = 0; i < n; ++i) {
        const float a = 6.2831853f * u(rng);
        pts.push_back({p.centre.x() + p.radius * std::cos(a), p.centre.y() + p.radius * std::sin(a),
                       p.z0 + (p.z1 - p.z0) * u(rng)});
      }
    }
    return pts;
  }
};

// True sensor pose at time t: 1.2 m/s along a gentle curve, yaw turning, waves rolling
// and pitching the sensor by up to 4 degrees, 0.2 m heave.
inline Pose truePose(double t) {
  const double x = 1.2 * t, y = 2.0 * std::sin(0.08 * t), z = 1.0 + 0.2 * std::sin(1.3 * t);
  const double yaw = 10.0 * std::sin(0.05 * t), roll = 4.0 * std::sin(0.9 * t),
               pitch = 3.0 * std::sin(1.1 * t + 1);
  return poseFromXyzRpyDeg({x, y, z}, {roll, pitch, yaw});
}

// One scan at t: scene points within range, in the sensor frame, with range noise.
inline PointCloud syntheticScan(const SyntheticScene& scene, double t, unsigned seed,
                                float per_m2 = 60.0f, float range_m = 30.0f,
                                float noise_m = 0.02f) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0, noise_m);
  const Pose to_sensor = truePose(t).inverse();
  PointCloud c;
  c.timestamp_s = t;
  for (const auto& w : scene.sample(rng, per_m2)) {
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

// Writes scans 0..n-1 at 10 Hz to dir/NNNNNN.pcd with timestamps.txt; scans listed in
// `sky` are near-empty. Returns the truth trajectory.
inline Trajectory writeSyntheticFolder(const std::filesystem::path& dir, int n,
                                       const std::vector<int>& sky = {}, float per_m2 = 60.0f) {
  std::filesystem::create_directories(dir);
  const SyntheticScene scene = SyntheticScene::quay();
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

}  // namespace wl::test
