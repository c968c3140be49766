#include "core/occupancy/surface_planes.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace wl {

namespace {

// 21 bits per axis, offset so that +-2^20 cells around the origin fit.
constexpr std::int64_t kOffset = std::int64_t{1} << 20;
constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;

}  // namespace

SurfacePlaneField::SurfacePlaneField(const Params& p) : p_(p) {
  if (!(std::isfinite(p.fine_cell_m) && p.fine_cell_m > 0 && std::isfinite(p.coarse_cell_m) &&
        p.coarse_cell_m >= p.fine_cell_m))
    throw UsageError("surface planes: cells must be positive, the coarse one no smaller");
  if (!(p.max_flatness > 0 && p.max_flatness <= 1))
    throw UsageError("surface planes: max_flatness must be in (0, 1], got " +
                     std::to_string(p.max_flatness));
  fine_.inv_cell = 1.0 / p.fine_cell_m;
  coarse_.inv_cell = 1.0 / p.coarse_cell_m;
}

Eigen::Vector3i SurfacePlaneField::Level::cellOf(const Eigen::Vector3f& p) const {
  return {static_cast<int>(std::floor(double(p.x()) * inv_cell)),
          static_cast<int>(std::floor(double(p.y()) * inv_cell)),
          static_cast<int>(std::floor(double(p.z()) * inv_cell))};
}

std::uint64_t SurfacePlaneField::Level::keyOf(const Eigen::Vector3i& c) {
  std::uint64_t key = 0;
  for (int a = 0; a < 3; ++a)
    key |= (static_cast<std::uint64_t>(std::int64_t{c[a]} + kOffset) & kMask) << (21 * a);
  return key;
}

void SurfacePlaneField::Level::add(const Eigen::Vector3f& q) {
  Moments& m = moments[keyOf(cellOf(q))];
  const Eigen::Vector3d x = q.cast<double>();
  if (m.n == 0) m.anchor = x;
  const Eigen::Vector3d d = x - m.anchor;
  ++m.n;
  m.sum += d;
  m.outer += d * d.transpose();
}

void SurfacePlaneField::Level::finish(std::size_t min_points, double max_flatness) {
  for (const auto& [key, m] : moments) {
    if (m.n < min_points) continue;
    const Eigen::Vector3d mean = m.sum / m.n;
    const Eigen::Matrix3d cov = m.outer / m.n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    if (es.info() != Eigen::Success) continue;
    const Eigen::Vector3d ev = es.eigenvalues();  // ascending
    if (!(ev(1) > 0) || ev(0) > max_flatness * ev(1)) continue;
    planes.emplace(key, SurfacePlane{(m.anchor + mean).cast<float>(),
                                     es.eigenvectors().col(0).normalized().cast<float>()});
  }
  moments.clear();
  moments.rehash(0);
}

void SurfacePlaneField::add(std::span<const Eigen::Vector3f> points) {
  for (const Eigen::Vector3f& q : points) {
    if (!q.allFinite()) continue;
    fine_.add(q);
    coarse_.add(q);
  }
}

void SurfacePlaneField::finish() {
  fine_.finish(p_.min_points, p_.max_flatness);
  coarse_.finish(p_.min_points, p_.max_flatness);
}

const SurfacePlane* SurfacePlaneField::planeAt(const Eigen::Vector3f& p) const {
  if (const auto it = fine_.planes.find(Level::keyOf(fine_.cellOf(p))); it != fine_.planes.end())
    return &it->second;
  if (const auto it = coarse_.planes.find(Level::keyOf(coarse_.cellOf(p)));
      it != coarse_.planes.end())
    return &it->second;
  return nullptr;
}

}  // namespace wl
