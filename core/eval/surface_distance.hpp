#pragma once
// Nearest-surface and nearest-point queries used by the surface metrics:
//  - MeshDistance: exact point-to-triangle distance to a mesh (CGAL AABB tree), also
//    telling which face is nearest;
//  - PointNeighbours: distance to the nearest point of a set (core/spatial's KdTree3f).
// Both answer batches in parallel (oneTBB) and report progress between chunks.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/mesh.hpp"

namespace wl {

struct NearestFace {
  std::vector<float> distance_m;
  std::vector<std::int64_t> face;  // -1 when the mesh has no (non-degenerate) face
};

class MeshDistance {
 public:
  // Degenerate (zero-area) faces are left out; they have no surface to be near.
  explicit MeshDistance(const TriangleMesh& mesh);
  ~MeshDistance();
  MeshDistance(const MeshDistance&) = delete;
  MeshDistance& operator=(const MeshDistance&) = delete;

  std::size_t faces() const;
  NearestFace query(const std::vector<Eigen::Vector3f>& points, Progress& progress) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class PointNeighbours {
 public:
  explicit PointNeighbours(const std::vector<Eigen::Vector3f>& points);  // keeps a reference
  ~PointNeighbours();
  PointNeighbours(const PointNeighbours&) = delete;
  PointNeighbours& operator=(const PointNeighbours&) = delete;

  // Distance from each query to its nearest point; +inf when the set is empty.
  std::vector<float> nearestDistance(const std::vector<Eigen::Vector3f>& queries,
                                     Progress& progress) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wl
