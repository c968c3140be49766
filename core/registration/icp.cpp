#include "core/registration/icp.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

#include "core/registration/kd_tree.hpp"
#include "core/registration/rigid_solvers.hpp"
#include "core/registration/voxel_map.hpp"

namespace wl {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
constexpr std::size_t kGrain = 256;
constexpr int kMaxNormalNeighbours = 32;

// --- Targets: nearest(q) within a bound, and a plane normal at a matched point. --------

// VoxelMap: the map's own cached neighbourhood normals (VoxelMap::voxelNormal).
class MapTarget {
 public:
  explicit MapTarget(const VoxelMap& m) : map_(m) {}
  bool empty() const { return map_.empty(); }
  bool nearest(const Eigen::Vector3f& q, float r, Eigen::Vector3f* pt, std::uint32_t* id) const {
    VoxelMap::Neighbour nb;
    if (!map_.nearest(q, r, &nb)) return false;
    *pt = nb.point;
    *id = nb.voxel;
    return true;
  }
  bool normal(std::uint32_t voxel, Eigen::Vector3f* n) const { return map_.voxelNormal(voxel, n); }

 private:
  const VoxelMap& map_;
};

// PointCloud: a k-d tree; normals given, precomputed (point-to-plane) or estimated on the
// fly from the k nearest target points (only for the final degeneracy pass).
class CloudTarget {
 public:
  CloudTarget(const PointCloud& c, const IcpParams& p)
      : cloud_(c), tree_(c.points), k_(std::clamp(p.normal_neighbours, 4, kMaxNormalNeighbours)) {
    if (c.hasNormals()) {
      normals_ = c.normals;
      valid_.assign(c.size(), 1);
      for (std::size_t i = 0; i < c.size(); ++i)
        valid_[i] = normals_[i].allFinite() && normals_[i].squaredNorm() > 0.5f;
    } else if (p.metric == IcpMetric::PointToPlane) {
      normals_.resize(c.size());
      valid_.assign(c.size(), 0);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, c.size(), kGrain),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i)
                            valid_[i] = estimate(static_cast<std::uint32_t>(i), &normals_[i]);
                        });
    }
  }
  bool empty() const { return cloud_.empty(); }
  bool nearest(const Eigen::Vector3f& q, float r, Eigen::Vector3f* pt, std::uint32_t* id) const {
    float d2 = 0;
    if (!tree_.nearest(q, r, id, &d2)) return false;
    *pt = cloud_.points[*id];
    return true;
  }
  bool normal(std::uint32_t i, Eigen::Vector3f* n) const {
    if (!normals_.empty()) {
      *n = normals_[i];
      return valid_[i] != 0;
    }
    return estimate(i, n);
  }

 private:
  bool estimate(std::uint32_t i, Eigen::Vector3f* n) const {
    std::uint32_t idx[kMaxNormalNeighbours];
    float d2[kMaxNormalNeighbours];
    Eigen::Vector3f pts[kMaxNormalNeighbours];
    const int found = tree_.knn(cloud_.points[i], k_, idx, d2);
    for (int j = 0; j < found; ++j) pts[j] = cloud_.points[idx[j]];
    return planeNormalPca(pts, found, n);
  }
  const PointCloud& cloud_;
  KdTree3f tree_;
  int k_;
  std::vector<Eigen::Vector3f> normals_;
  std::vector<std::uint8_t> valid_;
};

// --- One pass over the correspondences, reduced in parallel. ----------------------------

double kernelWeight(RobustKernel k, double r, double scale) {
  switch (k) {
    case RobustKernel::Huber: return r <= scale ? 1.0 : scale / r;         // IRLS weight
    case RobustKernel::Cauchy: return 1.0 / (1.0 + (r * r) / (scale * scale));
    case RobustKernel::None: break;
  }
  return 1.0;
}

struct Sums {
  PairMoments moments;                // point-to-point
  Mat6 H = Mat6::Zero();              // point-to-plane normal equations
  Vec6 g = Vec6::Zero();
  std::size_t matched = 0, overlapping = 0, planes = 0;
  double sq = 0;                      // sum of squared correspondence distances
  Eigen::Vector3d psum = Eigen::Vector3d::Zero();  // matched source points (final pass)
  double p2sum = 0;
  void merge(const Sums& o) {
    moments.merge(o.moments);
    H += o.H;
    g += o.g;
    matched += o.matched;
    overlapping += o.overlapping;
    planes += o.planes;
    sq += o.sq;
    psum += o.psum;
    p2sum += o.p2sum;
  }
};

enum class Pass { PointToPoint, PointToPlane, Final };

template <class Target>
Sums correspond(const Target& target, const std::vector<Eigen::Vector3f>& src, const Pose& T,
                const IcpParams& p, Pass pass) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const float bound = static_cast<float>(p.max_correspondence_m);
  const double overlap_d2 = std::pow(std::min(p.overlap_distance_m, p.max_correspondence_m), 2);
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, src.size(), kGrain), Sums{},
      [&](const tbb::blocked_range<std::size_t>& r, Sums s) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const Eigen::Vector3f pf = R * src[i] + t;
          Eigen::Vector3f qf;
          std::uint32_t id = 0;
          if (!target.nearest(pf, bound, &qf, &id)) continue;
          const Eigen::Vector3d pd = pf.cast<double>(), qd = qf.cast<double>();
          const double d2 = (pd - qd).squaredNorm();
          ++s.matched;
          s.sq += d2;
          if (pass == Pass::PointToPoint) {
            s.moments.add(pd, qd, kernelWeight(p.kernel, std::sqrt(d2), p.kernel_scale_m));
            continue;
          }
          Eigen::Vector3f nf;
          const bool plane = target.normal(id, &nf);
          if (pass == Pass::Final) {
            if (d2 <= overlap_d2) ++s.overlapping;
            s.psum += pd;
            s.p2sum += pd.squaredNorm();
            if (!plane) continue;
            ++s.planes;
            Vec6 J;
            const Eigen::Vector3d n = nf.cast<double>();
            J << pd.cross(n), n;
            s.H.noalias() += J * J.transpose();
            continue;
          }
          // r = n.(p - q), J = [p x n; n] for the increment exp(xi) T. A target point
          // with no reliable plane (a ring line, an edge) is left out: falling back to
          // point-to-point rows would bring back that metric's sampling bias.
          if (!plane) continue;
          const Eigen::Vector3d n = nf.cast<double>();
          const double res = n.dot(pd - qd);
          const double w = kernelWeight(p.kernel, std::abs(res), p.kernel_scale_m);
          Vec6 J;
          J << pd.cross(n), n;
          s.H.noalias() += w * J * J.transpose();
          s.g.noalias() += w * res * J;
          ++s.planes;
        }
        return s;
      },
      [](Sums a, const Sums& b) {
        a.merge(b);
        return a;
      });
}

template <class Target>
IcpResult runIcp(const Target& target, const PointCloud& source, const Pose& initial,
                 const IcpParams& p) {
  IcpResult res;
  res.transform = initial;
  std::vector<Eigen::Vector3f> src;
  src.reserve(source.size());
  for (const Eigen::Vector3f& q : source.points)
    if (q.allFinite()) src.push_back(q);
  res.source_points = src.size();
  const std::size_t min_corr = static_cast<std::size_t>(std::max(p.min_correspondences, 6));
  if (target.empty() || src.size() < min_corr || !initial.matrix().allFinite() ||
      !(p.max_correspondence_m > 0) || p.max_iterations < 1)
    return res;

  Pose T = initial;
  bool failed = false;
  const double conv_rot_rad = p.convergence_rotation_deg * M_PI / 180.0;
  for (int it = 1; it <= p.max_iterations; ++it) {
    const Pass pass = p.metric == IcpMetric::PointToPlane ? Pass::PointToPlane : Pass::PointToPoint;
    const Sums s = correspond(target, src, T, p, pass);
    if (s.matched < min_corr || (pass == Pass::PointToPlane && s.planes < min_corr)) {
      failed = true;
      break;
    }
    const std::optional<Pose> step =
        pass == Pass::PointToPoint ? umeyamaRigid(s.moments) : gaussNewtonStep(s.H, s.g);
    if (!step) {
      failed = true;
      break;
    }
    T = *step * T;
    res.iterations = it;
    const double dt = step->translation().norm();
    const double dr = Eigen::AngleAxisd(step->linear()).angle();
    if (dt < p.convergence_translation_m && dr < conv_rot_rad) {
      res.converged = true;
      break;
    }
  }
  res.transform = T;

  // Final figures at the returned pose.
  const Sums f = correspond(target, src, T, p, Pass::Final);
  res.correspondences = f.matched;
  res.goodness = static_cast<double>(f.matched) / static_cast<double>(src.size());
  res.overlap = static_cast<double>(f.overlapping) / static_cast<double>(src.size());
  if (f.matched > 0) {
    res.residual_rmse_m = std::sqrt(f.sq / static_cast<double>(f.matched));
    const Eigen::Vector3d c = f.psum / static_cast<double>(f.matched);
    const double L2 = f.p2sum / static_cast<double>(f.matched) - c.squaredNorm();
    if (f.planes >= 6) {
      res.degeneracy = translationDegeneracy(f.H, &res.degenerate_axis);
      res.degeneracy_6dof = degeneracyRatio(f.H, c, std::sqrt(std::max(L2, 0.0)));
    }
  }
  if (failed || f.matched < min_corr) res.converged = false;
  return res;
}

}  // namespace

IcpResult icp(const VoxelMap& target, const PointCloud& source, const Pose& initial,
              const IcpParams& p) {
  return runIcp(MapTarget(target), source, initial, p);
}

IcpResult icp(const PointCloud& target, const PointCloud& source, const Pose& initial,
              const IcpParams& p) {
  PointCloud finite;  // the k-d tree must not see NaNs
  const PointCloud* t = &target;
  bool all_finite = true;
  for (const auto& q : target.points) all_finite = all_finite && q.allFinite();
  if (!all_finite) {
    for (std::size_t i = 0; i < target.size(); ++i) {
      if (!target.points[i].allFinite()) continue;
      finite.points.push_back(target.points[i]);
      if (target.hasNormals()) finite.normals.push_back(target.normals[i]);
    }
    t = &finite;
  }
  if (target.hasNormals() && target.normals.size() != target.size()) {
    finite = *t;
    finite.normals.clear();
    t = &finite;
  }
  return runIcp(CloudTarget(*t, p), source, initial, p);
}

}  // namespace wl
