#include "core/surface/mesh_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "core/common/error.hpp"

namespace wl {
namespace {
using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
}  // namespace

struct MeshDistance::Impl {
  std::vector<Triangle> triangles;
  Tree tree;
};

MeshDistance::MeshDistance(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.faces.empty()) throw UsageError("MeshDistance: the mesh has no faces");
  mesh.checkConsistent();
  auto pt = [&](int i) {
    const auto& v = mesh.vertices[std::size_t(i)];
    return K::Point_3(v.x(), v.y(), v.z());
  };
  impl_->triangles.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) {
    Triangle t(pt(f[0]), pt(f[1]), pt(f[2]));
    if (!t.is_degenerate()) impl_->triangles.push_back(t);
  }
  if (impl_->triangles.empty()) throw UsageError("MeshDistance: every face is degenerate");
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

MeshDistance::~MeshDistance() = default;

double MeshDistance::distance(const Eigen::Vector3f& p) const {
  return std::sqrt(impl_->tree.squared_distance(K::Point_3(p.x(), p.y(), p.z())));
}

std::vector<float> MeshDistance::distances(const std::vector<Eigen::Vector3f>& points) const {
  std::vector<float> out(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i)
                        out[i] = float(distance(points[i]));
                    });
  return out;
}

double shareWithin(const std::vector<Eigen::Vector3f>& points, const TriangleMesh& mesh,
                   double max_distance_m) {
  if (points.empty()) return 0;
  if (mesh.faces.empty()) return 0;
  const MeshDistance md(mesh);
  const auto d = md.distances(points);
  std::size_t within = 0;
  for (float x : d) within += x <= max_distance_m;
  return double(within) / double(points.size());
}

}  // namespace wl
