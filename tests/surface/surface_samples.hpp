#pragma once
// Synthetic oriented samples with known surfaces for the surface tests.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "core/geometry/point_cloud.hpp"

namespace wl::test {

// Fibonacci lattice on a sphere: near-uniform spacing sqrt(4 pi r^2 / n), outward normals.
inline PointCloud fibonacciSphere(std::size_t n, double radius,
                                  const Eigen::Vector3d& centre = {0, 0, 0}) {
  PointCloud c;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (double(i) + 0.5) / double(n);
    const double rho = std::sqrt(1.0 - z * z);
    const double phi = golden * double(i);
    const Eigen::Vector3d u(rho * std::cos(phi), rho * std::sin(phi), z);
    c.points.push_back((centre + radius * u).cast<float>());
    c.normals.push_back(u.cast<float>());
  }
  return c;
}

// Uniform random samples on a sphere.
inline PointCloud randomSphere(std::size_t n, double radius, unsigned seed = 1) {
  PointCloud c;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    c.points.push_back((radius * u).cast<float>());
    c.normals.push_back(u.cast<float>());
  }
  return c;
}

// Jittered grid on the square [0, side]^2 at z = 0, normals +z.
inline PointCloud jitteredPlane(double side, double spacing, double jitter, unsigned seed = 2) {
  PointCloud c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const int n = int(std::round(side / spacing));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const bool edge = i == 0 || j == 0 || i == n || j == n;  // keep the outline exact
      c.points.emplace_back(float(i * spacing + (edge ? 0 : u(rng))),
                            float(j * spacing + (edge ? 0 : u(rng))), 0.f);
      c.normals.emplace_back(0.f, 0.f, 1.f);
    }
  return c;
}

// Regular grid samples on the surface of an axis-aligned box [0, size], outward normals
// per face (edge and corner points are shared by the faces, with the first face's normal).
inline PointCloud boxSurface(const Eigen::Vector3d& size, double spacing) {
  PointCloud c;
  const Eigen::Vector3i n = (size / spacing).array().round().cast<int>();
  for (int x = 0; x <= n.x(); ++x)
    for (int y = 0; y <= n.y(); ++y)
      for (int z = 0; z <= n.z(); ++z) {
        const bool bx0 = x == 0, bx1 = x == n.x(), by0 = y == 0, by1 = y == n.y(), bz0 = z == 0,
                   bz1 = z == n.z();
        if (!(bx0 || bx1 || by0 || by1 || bz0 || bz1)) continue;
        Eigen::Vector3d nrm = Eigen::Vector3d::Zero();
        nrm.x() = bx0 ? -1 : (bx1 ? 1 : 0);
        nrm.y() = by0 ? -1 : (by1 ? 1 : 0);
        nrm.z() = bz0 ? -1 : (bz1 ? 1 : 0);
        const Eigen::Vector3d p(x * size.x() / n.x(), y * size.y() / n.y(), z * size.z() / n.z());
        c.points.push_back(p.cast<float>());
        c.normals.push_back(nrm.normalized().cast<float>());  // corners: the diagonal
      }
  return c;
}

}  // namespace wl::test
