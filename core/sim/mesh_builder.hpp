#pragma once
// Small mesh primitives for the simulated scenes (boxes, cylinders, spheres, a lofted
// hull), each face with a LiDAR reflectivity, and the waterline split: faces crossing
// the water plane are cut along it so every face lies on one side and its `submerged`
// flag (centroid below the plane) is exact.
#include <Eigen/Geometry>
#include <vector>

#include "core/geometry/mesh.hpp"

namespace wl::sim {

// A pose at (x, y, z) with the structure frame's axes: where scene builders place parts.
inline Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

class MeshBuilder {
 public:
  // Axis-aligned (in `pose`) box of full edge lengths size_m centred on pose's origin.
  void addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size_m, float reflectivity);
  // Cylinder from p0 to p1 (centres of the end caps) with `segments` sides.
  void addCylinder(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius_m,
                   int segments, bool caps, float reflectivity);
  // Ellipsoid with semi-axes radii_m (a sphere when all equal), axes of `pose`.
  void addEllipsoid(const Eigen::Isometry3d& pose, const Eigen::Vector3d& radii_m, int rings,
                    int segments, float reflectivity);
  // Loft through closed rings of equal vertex count; the first and last rings are
  // closed by fans; faces are oriented outward whichever way the rings run.
  void addLoft(const std::vector<std::vector<Eigen::Vector3d>>& rings, float reflectivity);

  // Cuts every face crossing z = level_m along that plane (shared cut vertices, no
  // cracks) and sets face_submerged from each face's centroid.
  void splitAtWaterline(double level_m);

  const TriangleMesh& mesh() const { return mesh_; }
  const std::vector<float>& reflectivity() const { return reflectivity_; }  // per face

 private:
  int addVertex(const Eigen::Vector3d& p);
  void addFace(int a, int b, int c, float reflectivity);

  TriangleMesh mesh_;
  std::vector<float> reflectivity_;
};

}  // namespace wl::sim
