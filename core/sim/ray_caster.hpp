#pragma once
// Ray casting against a triangle mesh with Intel Embree 3. Rays are given in the
// mesh's frame. castPacket16 uses rtcIntersect16 (coherent packets, e.g. 16 lasers
// of one firing); castOne uses rtcIntersect1. Thread-safe for concurrent casts.
#include <Eigen/Core>
#include <memory>

#include "core/geometry/mesh.hpp"

namespace wl::sim {

struct RayHit {
  float t = -1;       // distance along the (unit) direction; < 0: miss
  unsigned face = 0;  // primitive id
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // unit geometric normal (mesh frame)
  bool hit() const { return t >= 0; }
};

class RayCaster {
 public:
  explicit RayCaster(const TriangleMesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  RayHit castOne(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_max) const;
  // n <= 16 rays; dirs unit length; writes hits[0..n).
  void castPacket16(const Eigen::Vector3f* origins, const Eigen::Vector3f* dirs, int n, float t_max,
                    RayHit* hits) const;
  bool empty() const { return empty_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool empty_ = true;
};

}  // namespace wl::sim
