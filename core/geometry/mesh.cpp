#include "core/geometry/mesh.hpp"

#include <Eigen/Geometry>  // cross()

#include "core/common/error.hpp"

namespace wl {

Bounds3f TriangleMesh::bounds() const {
  Bounds3f b;
  for (const auto& v : vertices) b.extend(v);
  return b;
}

double TriangleMesh::area() const {
  double a = 0.0;
  for (const auto& f : faces) {
    const Eigen::Vector3d p0 = vertices[f[0]].cast<double>();
    const Eigen::Vector3d p1 = vertices[f[1]].cast<double>();
    const Eigen::Vector3d p2 = vertices[f[2]].cast<double>();
    a += 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  return a;
}

void TriangleMesh::checkConsistent() const {
  const int n = static_cast<int>(vertices.size());
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || f[k] >= n) throw Error("TriangleMesh: face index out of range");
  if (!vertex_normals.empty() && vertex_normals.size() != vertices.size())
    throw Error("TriangleMesh: vertex_normals size differs from vertices");
  if (!face_submerged.empty() && face_submerged.size() != faces.size())
    throw Error("TriangleMesh: face_submerged size differs from faces");
  if (!vertex_source.empty() && vertex_source.size() != vertices.size())
    throw Error("TriangleMesh: vertex_source size differs from vertices");
}

}  // namespace wl
