#include "core/eval/surface_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

#include "core/spatial/kd_tree.hpp"

namespace wl {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point3 = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using TriangleIt = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

// Queries are answered in chunks so progress (and cancellation) is checked from the
// calling thread every few tens of milliseconds.
constexpr std::size_t kChunk = 1 << 15;

template <typename Fn>
void chunked(std::size_t n, Progress& progress, const Fn& fn) {
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    progress.update(begin, n);
    const std::size_t end = std::min(n, begin + kChunk);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 256), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) fn(i);
    });
  }
  progress.update(n, n);
}

}  // namespace

struct MeshDistance::Impl {
  std::vector<Triangle3> triangles;
  std::vector<std::int64_t> face_of;  // triangle index -> mesh face index
  Tree tree;
};

MeshDistance::MeshDistance(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  mesh.checkConsistent();
  impl_->triangles.reserve(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& ix = mesh.faces[f];
    auto pt = [&](int k) {
      const Eigen::Vector3f& v = mesh.vertices[ix[k]];
      return Point3(v.x(), v.y(), v.z());
    };
    Triangle3 t(pt(0), pt(1), pt(2));
    if (t.is_degenerate()) continue;
    impl_->triangles.push_back(t);
    impl_->face_of.push_back(static_cast<std::int64_t>(f));
  }
  if (!impl_->triangles.empty()) {
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    impl_->tree.build();
    impl_->tree.accelerate_distance_queries();
  }
}

MeshDistance::~MeshDistance() = default;

std::size_t MeshDistance::faces() const { return impl_->triangles.size(); }

NearestFace MeshDistance::query(const std::vector<Eigen::Vector3f>& points,
                                Progress& progress) const {
  NearestFace out;
  out.distance_m.assign(points.size(), std::numeric_limits<float>::infinity());
  out.face.assign(points.size(), -1);
  if (impl_->triangles.empty()) return out;
  const auto begin = impl_->triangles.cbegin();
  chunked(points.size(), progress, [&](std::size_t i) {
    const Point3 q(points[i].x(), points[i].y(), points[i].z());
    const auto hit = impl_->tree.closest_point_and_primitive(q);
    out.distance_m[i] = static_cast<float>(std::sqrt(CGAL::squared_distance(q, hit.first)));
    out.face[i] = impl_->face_of[static_cast<std::size_t>(hit.second - begin)];
  });
  return out;
}

struct PointNeighbours::Impl {
  std::unique_ptr<KdTree3f> tree;
};

PointNeighbours::PointNeighbours(const std::vector<Eigen::Vector3f>& points)
    : impl_(std::make_unique<Impl>()) {
  if (!points.empty()) impl_->tree = std::make_unique<KdTree3f>(points);
}

PointNeighbours::~PointNeighbours() = default;

std::vector<float> PointNeighbours::nearestDistance(const std::vector<Eigen::Vector3f>& queries,
                                                    Progress& progress) const {
  std::vector<float> d(queries.size(), std::numeric_limits<float>::infinity());
  if (!impl_->tree) return d;
  chunked(queries.size(), progress, [&](std::size_t i) {
    std::uint32_t idx = 0;
    float dist_sq = 0;
    if (impl_->tree->knn(queries[i], 1, &idx, &dist_sq) == 1) d[i] = std::sqrt(dist_sq);
  });
  return d;
}

}  // namespace wl
