#pragma once
// Indexed triangle mesh, float vertices in metres.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), used with every mesh
#include <cstdint>
#include <vector>

#include "core/geometry/bounds.hpp"

namespace wl {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> faces;           // counter-clockwise seen from outside
  std::vector<Eigen::Vector3f> vertex_normals;  // optional
  std::vector<std::uint8_t> face_submerged;     // optional per face: 1 below the waterline
  // Optional per vertex: the PointSource (0 LiDAR, 1 sonar) of the nearest input point.
  std::vector<std::uint8_t> vertex_source;

  std::size_t vertexCount() const { return vertices.size(); }
  std::size_t faceCount() const { return faces.size(); }
  bool empty() const { return faces.empty(); }
  Bounds3f bounds() const;
  double area() const;
  // Throws wl::Error if a face index is out of range or a channel size disagrees.
  void checkConsistent() const;
};

}  // namespace wl
