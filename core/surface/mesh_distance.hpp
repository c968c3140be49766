#pragma once
// Unsigned distance from points to a triangle mesh (CGAL AABB tree over the faces,
// queries in parallel). Used for BPA completeness (share of input points within one
// radius of the mesh), Poisson accuracy and the benchmarks.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/geometry/mesh.hpp"

namespace wl {

class MeshDistance {
 public:
  explicit MeshDistance(const TriangleMesh& mesh);  // mesh must have at least one face
  ~MeshDistance();
  MeshDistance(const MeshDistance&) = delete;
  MeshDistance& operator=(const MeshDistance&) = delete;

  double distance(const Eigen::Vector3f& p) const;
  std::vector<float> distances(const std::vector<Eigen::Vector3f>& points) const;  // parallel

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Share of points whose distance to the mesh is at most max_distance_m (0 for no faces).
double shareWithin(const std::vector<Eigen::Vector3f>& points, const TriangleMesh& mesh,
                   double max_distance_m);

}  // namespace wl
