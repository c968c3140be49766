#include "core/sonar/consistency.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace wl::sonar {

std::uint64_t LidarSurfaceIndex::key(int a, int b) const {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

Eigen::Vector2i LidarSurfaceIndex::column(const Eigen::Vector3f& p) const {
  return {static_cast<int>(std::floor(p.dot(e1_) / p_.column_m)),
          static_cast<int>(std::floor(p.dot(e2_) / p_.column_m))};
}

LidarSurfaceIndex::LidarSurfaceIndex(const std::vector<Eigen::Vector3f>& pts,
                                     const Eigen::Vector3d& up_d, const ConsistencyParams& p)
    : p_(p) {
  const Eigen::Vector3f up = up_d.normalized().cast<float>();
  e1_ = up.unitOrthogonal();
  e2_ = up.cross(e1_);
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3f>> columns;
  for (const Eigen::Vector3f& q : pts) {
    if (!q.allFinite()) continue;
    const Eigen::Vector2i c = column(q);
    columns[key(c.x(), c.y())].push_back(q);
  }
  const float max_up = static_cast<float>(std::sin(p_.max_tilt_deg * M_PI / 180));
  for (auto& [k, all] : columns) {
    float low = std::numeric_limits<float>::infinity();
    for (const auto& q : all) low = std::min(low, q.dot(up));
    std::vector<Eigen::Vector3f> v;
    for (const auto& q : all)
      if (q.dot(up) < low + static_cast<float>(p_.low_band_m)) v.push_back(q);
    if (static_cast<int>(v.size()) < p_.min_points) continue;
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const auto& q : v) mean += q;
    mean /= static_cast<float>(v.size());
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (const auto& q : v) cov += (q - mean) * (q - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es(cov);
    const Eigen::Vector3f ev = es.eigenvalues();                    // ascending
    if (!(ev(1) > 0) || ev(0) > p_.max_flatness * ev(1)) continue;  // not a plane
    const Eigen::Vector3f n = es.eigenvectors().col(0);
    if (std::abs(n.dot(up)) > max_up) continue;  // not vertical: cannot continue down
    planes_[k] = {mean, n};
  }
}

const LidarSurfaceIndex::Plane* LidarSurfaceIndex::nearest(const Eigen::Vector3f& q) const {
  const Eigen::Vector2i c = column(q);
  const Plane* best = nullptr;
  float best_d = 0;
  for (int da = -1; da <= 1; ++da)
    for (int db = -1; db <= 1; ++db) {
      const auto it = planes_.find(key(c.x() + da, c.y() + db));
      if (it == planes_.end()) continue;
      const float d = std::abs(it->second.normal.dot(q - it->second.centre));
      if (!best || d < best_d) best = &it->second, best_d = d;
    }
  return best;
}

double LidarSurfaceIndex::residual(const Eigen::Vector3f& q) const {
  const Plane* p = nearest(q);
  return p ? std::abs(p->normal.dot(q - p->centre)) : -1.0;
}

ConsistencyScore LidarSurfaceIndex::score(const std::vector<Eigen::Vector3f>& pts) const {
  struct Acc {
    double sq = 0;
    std::uint64_t matched = 0, inliers = 0, points = 0;
  };
  const Acc a = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, pts.size(), 2048), Acc{},
      [&](const tbb::blocked_range<std::size_t>& r, Acc acc) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          if (!pts[i].allFinite()) continue;  // a detection whose ping has no pose
          ++acc.points;
          const double d = residual(pts[i]);
          if (d < 0) continue;
          ++acc.matched;
          acc.inliers += d < p_.cap_m;
          const double c = std::min(d, p_.cap_m);
          acc.sq += c * c;
        }
        return acc;
      },
      [](Acc x, const Acc& y) {
        x.sq += y.sq;
        x.matched += y.matched;
        x.inliers += y.inliers;
        x.points += y.points;
        return x;
      });
  ConsistencyScore s;
  s.points = a.points;
  s.matched = a.matched;
  s.rms_m = a.matched ? std::sqrt(a.sq / static_cast<double>(a.matched)) : 0;
  s.inlier_fraction = a.matched ? static_cast<double>(a.inliers) / a.matched : 0;
  return s;
}

}  // namespace wl::sonar
