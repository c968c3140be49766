#include "core/geometry/point_cloud.hpp"

#include "core/common/error.hpp"

namespace wl {

void PointCloud::reserve(std::size_t n) {
  points.reserve(n);
  if (hasIntensity()) intensity.reserve(n);
  if (hasNormals()) normals.reserve(n);
  if (hasSource()) source.reserve(n);
}

void PointCloud::clear() {
  points.clear();
  intensity.clear();
  normals.clear();
  source.clear();
}

void PointCloud::append(const PointCloud& o) {
  const std::size_t n0 = size();
  const std::size_t n1 = n0 + o.size();
  auto merge = [&](auto& mine, const auto& theirs, auto fill) {
    if (mine.empty() && theirs.empty()) return;
    if (mine.empty()) mine.assign(n0, fill);
    if (theirs.empty())
      mine.resize(n1, fill);
    else
      mine.insert(mine.end(), theirs.begin(), theirs.end());
  };
  merge(intensity, o.intensity, 0.0f);
  merge(normals, o.normals, Eigen::Vector3f::Zero().eval());
  merge(source, o.source, std::uint8_t{0});
  points.insert(points.end(), o.points.begin(), o.points.end());
}

Bounds3f PointCloud::bounds() const {
  Bounds3f b;
  for (const auto& p : points) b.extend(p);
  return b;
}

void PointCloud::checkConsistent() const {
  const auto n = size();
  if ((hasIntensity() && intensity.size() != n) || (hasNormals() && normals.size() != n) ||
      (hasSource() && source.size() != n))
    throw Error("PointCloud: a channel's size differs from the number of points");
}

}  // namespace wl
