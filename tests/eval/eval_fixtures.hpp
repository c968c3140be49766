#pragma once
// Small meshes with known geometry for the eval tests.
#include <Eigen/Geometry>

#include "core/geometry/mesh.hpp"

namespace wl::test {

// Planar quad a-b-c-d (counter-clockwise) split into an n x n grid of cells (2 n^2
// triangles), every face with the given submerged flag.
inline void addQuad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                    const Eigen::Vector3f& c, const Eigen::Vector3f& d, std::uint8_t submerged,
                    int n = 4) {
  const int base = static_cast<int>(m.vertices.size());
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const float u = float(i) / float(n), v = float(j) / float(n);
      m.vertices.push_back((1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d);
    }
  const auto idx = [&](int i, int j) { return base + i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.faces.emplace_back(idx(i, j), idx(i + 1, j), idx(i + 1, j + 1));
      m.faces.emplace_back(idx(i, j), idx(i + 1, j + 1), idx(i, j + 1));
      m.face_submerged.push_back(submerged);
      m.face_submerged.push_back(submerged);
    }
}

// Closed axis-aligned box [lo, hi] (in `pose`), six quads, all above the waterline.
inline TriangleMesh box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                        const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity()) {
  TriangleMesh m;
  const auto p = [&](int x, int y, int z) {
    return Eigen::Vector3f(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
  };
  addQuad(m, p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0), 0);  // bottom
  addQuad(m, p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1), 0);  // top
  addQuad(m, p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1), 0);  // -y
  addQuad(m, p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0), 0);  // +y
  addQuad(m, p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0), 0);  // -x
  addQuad(m, p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1), 0);  // +x
  for (auto& v : m.vertices) v = pose * v;
  return m;
}

inline TriangleMesh transformed(TriangleMesh m, const Eigen::Isometry3f& t) {
  for (auto& v : m.vertices) v = t * v;
  return m;
}

}  // namespace wl::test
