#pragma once
// Random point sets for the nearest-neighbour tests: a LiDAR-like view of a deck, a wall
// and a pillar plus clutter, and query points spread over and around it.
#include <Eigen/Core>
#include <random>
#include <vector>

namespace wl::test {

// n points on three planes (z = 0, y = 2, x = -3) and in the box [-5, 5]^3, a quarter each.
inline std::vector<Eigen::Vector3f> sceneCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-5.f, 5.f);
  std::vector<Eigen::Vector3f> p;
  for (std::size_t i = 0; i < n; ++i) {
    switch (i % 4) {
      case 0:
        p.push_back({u(rng), u(rng), 0.f});
        break;
      case 1:
        p.push_back({u(rng), 2.f, u(rng)});
        break;
      case 2:
        p.push_back({-3.f, u(rng), u(rng)});
        break;
      default:
        p.push_back({u(rng), u(rng), u(rng)});
        break;
    }
  }
  return p;
}

// n query points uniform in [-6, 6]^3.
inline std::vector<Eigen::Vector3f> queryPoints(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-6.f, 6.f);
  std::vector<Eigen::Vector3f> q;
  for (std::size_t i = 0; i < n; ++i) q.push_back({u(rng), u(rng), u(rng)});
  return q;
}

}  // namespace wl::test
