#include "core/registration/icp.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/registration/cached_normal.hpp"
#include "core/registration/nearest_cache.hpp"
#include "core/registration/rigid_solvers.hpp"
#include "core/registration/voxel_map.hpp"
#include "core/spatial/kd_tree.hpp"
#include "core/spatial/nearest_tree.hpp"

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
  int within(const Eigen::Vector3f& q, float r, Eigen::Vector3f* pts, std::uint32_t* ids,
             int capacity) const {
    VoxelMap::Neighbour nb[NearestCache::kCapacity];
    const int n = map_.within(q, r, nb, std::min(capacity, NearestCache::kCapacity));
    for (int k = 0; k < std::min(n, capacity); ++k) {
      pts[k] = nb[k].point;
      ids[k] = nb[k].voxel;
    }
    return n;
  }
  bool normal(std::uint32_t voxel, Eigen::Vector3f* n) const { return map_.voxelNormal(voxel, n); }

 private:
  const VoxelMap& map_;
};

// --- One pass over the correspondences, reduced in parallel. ----------------------------

double kernelWeight(RobustKernel k, double r, double scale) {
  switch (k) {
    case RobustKernel::Huber:
      return r <= scale ? 1.0 : scale / r;  // IRLS weight
    case RobustKernel::Cauchy:
      return 1.0 / (1.0 + (r * r) / (scale * scale));
    case RobustKernel::None:
      break;
  }
  return 1.0;
}

struct Sums {
  PairMoments moments;    // point-to-point
  Mat6 H = Mat6::Zero();  // point-to-plane normal equations
  Vec6 g = Vec6::Zero();
  std::size_t matched = 0, overlapping = 0, planes = 0;
  double sq = 0;                                   // sum of squared correspondence distances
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

enum class Pass { PointToPoint, PointToPlane, PlaneToPlane, Final };

// Plane covariance of a unit normal n: I - (1 - eps) n n^T (eigenvalues eps, 1, 1).
Eigen::Matrix3d planeCovariance(const Eigen::Vector3d& n, double eps) {
  return Eigen::Matrix3d::Identity() - (1.0 - eps) * n * n.transpose();
}

// The rows each correspondence p (scan point in the map) -> q (its nearest map point)
// adds to the normal equations, per pass. Increments exp(xi) T with xi = [w, v] rotate
// about `centre`.

// Point-to-point rows e = p - q, J = [-[p - c]x, I].
inline Eigen::Matrix<double, 3, 6> pointJacobian(const Eigen::Vector3d& pd,
                                                 const Eigen::Vector3d& centre) {
  Eigen::Matrix<double, 3, 6> Jp;
  const Eigen::Vector3d pc = pd - centre;
  Jp.leftCols<3>() << 0, pc.z(), -pc.y(), -pc.z(), 0, pc.x(), pc.y(), -pc.x(), 0;
  Jp.rightCols<3>().setIdentity();
  return Jp;
}

// Generalized ICP (plane-to-plane): d = p - q weighed by (C_q + R C_p R^T)^-1, each C the
// covariance of a local plane (or the identity where a cloud has no plane there).
inline void addPlaneToPlaneRows(Sums& s, const Eigen::Vector3d& pd, const Eigen::Vector3d& qd,
                                bool plane, const Eigen::Vector3f& nf, const Eigen::Vector3f& ns,
                                const Eigen::Matrix3f& R, const Eigen::Vector3d& centre,
                                const IcpParams& p) {
  const double eps = p.gicp_epsilon;
  Eigen::Matrix3d C = plane ? planeCovariance(nf.cast<double>(), eps) : Eigen::Matrix3d::Identity();
  C += ns.allFinite() && ns.squaredNorm() > 0.5f ? planeCovariance((R * ns).cast<double>(), eps)
                                                 : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d M = C.inverse();
  const Eigen::Vector3d e = pd - qd;
  // The kernel acts on the Mahalanobis distance expressed in metres (for two agreeing
  // planes: the distance along their normal).
  const double r = std::sqrt(std::max(e.dot(M * e), 0.0) * 2.0 * eps);
  const double w = kernelWeight(p.kernel, r, p.kernel_scale_m);
  const Eigen::Matrix<double, 3, 6> Jp = pointJacobian(pd, centre);
  const Eigen::Matrix<double, 6, 3> JtM = Jp.transpose() * M;
  s.H.noalias() += w * JtM * Jp;
  s.g.noalias() += w * JtM * e;
  ++s.planes;
}

// The final pass: overlap, moments of the matched points, and the point-to-plane Hessian
// at the returned pose (about the map origin) for the degeneracy figures.
inline void addFinalRows(Sums& s, const Eigen::Vector3d& pd, double d2, double overlap_d2,
                         bool plane, const Eigen::Vector3f& nf) {
  if (d2 <= overlap_d2) ++s.overlapping;
  s.psum += pd;
  s.p2sum += pd.squaredNorm();
  if (!plane) return;
  ++s.planes;
  Vec6 J;
  const Eigen::Vector3d n = nf.cast<double>();
  J << pd.cross(n), n;
  s.H.noalias() += J * J.transpose();
}

// Point-to-plane: r = n.(p - q), J = [(p - c) x n; n]. A target point with no reliable
// plane (a ring line, an edge) adds point-to-point rows with point_fallback (poles, posts
// and edges keep constraining the directions the planes leave free), else none.
inline void addPointToPlaneRows(Sums& s, const Eigen::Vector3d& pd, const Eigen::Vector3d& qd,
                                bool plane, const Eigen::Vector3f& nf,
                                const Eigen::Vector3d& centre, const IcpParams& p) {
  if (!plane) {
    if (!p.point_fallback) return;
    const Eigen::Vector3d e = pd - qd;
    const double w = kernelWeight(p.kernel, e.norm(), p.kernel_scale_m);
    const Eigen::Matrix<double, 3, 6> Jp = pointJacobian(pd, centre);
    s.H.noalias() += w * Jp.transpose() * Jp;
    s.g.noalias() += w * Jp.transpose() * e;
    ++s.planes;
    return;
  }
  const Eigen::Vector3d n = nf.cast<double>();
  const double res = n.dot(pd - qd);
  const double w = kernelWeight(p.kernel, std::abs(res), p.kernel_scale_m);
  Vec6 J;
  J << (pd - centre).cross(n), n;
  s.H.noalias() += w * J * J.transpose();
  s.g.noalias() += w * res * J;
  ++s.planes;
}

template <class Target>
Sums correspond(const Target& target, const std::vector<Eigen::Vector3f>& src, const Pose& T,
                const IcpParams& p, Pass pass, NearestCache& cache,
                const std::vector<Eigen::Vector3f>* src_normals = nullptr) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  // Increments rotate about the sensor's position in the map (T's translation), not the
  // map origin: rotation and translation then decouple, so damping and step clamps act
  // on what they name.
  const Eigen::Vector3d centre = T.translation();
  const float bound = static_cast<float>(p.max_correspondence_m);
  const double overlap_d2 = std::pow(std::min(p.overlap_distance_m, p.max_correspondence_m), 2);
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, src.size(), kGrain), Sums{},
      [&](const tbb::blocked_range<std::size_t>& r, Sums s) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const Eigen::Vector3f pf = R * src[i] + t;
          Eigen::Vector3f qf;
          std::uint32_t id = 0;
          if (!cache.nearest(target, i, pf, bound, &qf, &id)) continue;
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
          if (pass == Pass::PlaneToPlane)
            addPlaneToPlaneRows(s, pd, qd, plane, nf, (*src_normals)[i], R, centre, p);
          else if (pass == Pass::Final)
            addFinalRows(s, pd, d2, overlap_d2, plane, nf);
          else
            addPointToPlaneRows(s, pd, qd, plane, nf, centre, p);
        }
        return s;
      },
      [](Sums a, const Sums& b) {
        a.merge(b);
        return a;
      });
}

// The source's own PCA normals (its frame) for plane-to-plane, zero where no plane.
std::vector<Eigen::Vector3f> sourceNormals(const std::vector<Eigen::Vector3f>& src,
                                           const IcpParams& p) {
  std::vector<Eigen::Vector3f> src_normals(src.size(), Eigen::Vector3f::Zero());
  const KdTree3f tree(src);
  const int k = std::clamp(p.source_neighbours, 4, kMaxNormalNeighbours);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, src.size(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::uint32_t idx[kMaxNormalNeighbours];
                      float d2[kMaxNormalNeighbours];
                      Eigen::Vector3f pts[kMaxNormalNeighbours];
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const int found = tree.knn(src[i], k, idx, d2);
                        for (int j = 0; j < found; ++j) pts[j] = src[idx[j]];
                        Eigen::Vector3f n;
                        if (planeNormalPca(pts, found, &n)) src_normals[i] = n;
                      }
                    });
  return src_normals;
}

// One step of the plane metrics from their normal equations at T: the position prior,
// damped Gauss-Newton, and the clamp to max_step_deg and half the bound. nullopt when the
// system is singular.
std::optional<Pose> planeMetricStep(const Sums& s, const Pose& T, const IcpParams& p) {
  Mat6 H = s.H;
  Vec6 g = s.g;
  if (p.prior_sigma_m > 0) {
    // Gaussian prior on the sensor position (the motion model's prediction): with the
    // centred increment the position moves by v, so the prior adds w |d + v|^2, d the
    // current offset from the prediction. Its weight is that of every row's kernel scale
    // against the prior's sigma: it decides only the directions the structure leaves free
    // or periodic (a jetty's pillar rows every 4 m).
    const double w =
        static_cast<double>(s.planes) * std::pow(p.kernel_scale_m / p.prior_sigma_m, 2);
    H.bottomRightCorner<3, 3>() += w * Eigen::Matrix3d::Identity();
    g.tail<3>() += w * (T.translation() - p.prior_translation);
  }
  if (p.prior_share > 0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(s.H.bottomRightCorner<3, 3>(),
                                                            Eigen::EigenvaluesOnly);
    const double w = p.prior_share * std::max(es.eigenvalues()(2), 0.0);
    H.bottomRightCorner<3, 3>() += w * Eigen::Matrix3d::Identity();
    g.tail<3>() += w * (T.translation() - p.prior_translation);
  }
  // Damped Gauss-Newton (Levenberg-Marquardt with a fixed damping): a structure of a few
  // plane orientations leaves directions the normals barely constrain, and an undamped
  // step along them is noise amplified without bound. The step is then clamped to
  // max_step_deg / half the bound, so a wrong early match set cannot throw the scan out
  // of the basin.
  const double scale = std::max(H.diagonal().maxCoeff(), 1e-12);
  for (int k = 0; k < 6; ++k) H(k, k) += p.damping * H(k, k) + 1e-6 * scale;
  std::optional<Pose> step = gaussNewtonStep(H, g);
  if (step) {
    const double angle = Eigen::AngleAxisd(step->linear()).angle();
    const double max_rot = p.max_step_deg * M_PI / 180.0;
    const double max_tr = 0.5 * p.max_correspondence_m;
    const double f =
        std::min({1.0, angle > max_rot ? max_rot / angle : 1.0,
                  step->translation().norm() > max_tr ? max_tr / step->translation().norm() : 1.0});
    if (f < 1.0) step = scaleMotion(*step, f);
  }
  return step;
}

// The increment applied to T: point-to-point's about the map origin; the plane metrics'
// about the sensor position c, p' = R (p - c) + c + v.
Pose applyStep(const Pose& step, const Pose& T, bool about_sensor) {
  if (!about_sensor) return step * T;
  const Eigen::Vector3d c = T.translation();
  Pose about = Pose::Identity();
  about.linear() = step.linear();
  about.translation() = c - step.linear() * c + step.translation();
  return about * T;
}

// The result's figures from the final pass at the returned pose.
void finalFigures(const Sums& f, std::size_t source_points, IcpResult& res) {
  res.correspondences = f.matched;
  res.goodness = static_cast<double>(f.matched) / static_cast<double>(source_points);
  res.overlap = static_cast<double>(f.overlapping) / static_cast<double>(source_points);
  if (f.matched == 0) return;
  res.residual_rmse_m = std::sqrt(f.sq / static_cast<double>(f.matched));
  const Eigen::Vector3d c = f.psum / static_cast<double>(f.matched);
  const double L2 = f.p2sum / static_cast<double>(f.matched) - c.squaredNorm();
  if (f.planes >= 6) {
    res.degeneracy = translationDegeneracy(f.H, &res.degenerate_axis);
    res.degeneracy_6dof = degeneracyRatio(f.H, c, std::sqrt(std::max(L2, 0.0)));
  }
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
      !(p.max_correspondence_m > 0) || p.max_iterations < 0)
    return res;
  const std::vector<Eigen::Vector3f> src_normals =
      p.metric == IcpMetric::PlaneToPlane ? sourceNormals(src, p) : std::vector<Eigen::Vector3f>{};
  const Pass pass = p.metric == IcpMetric::PointToPlane   ? Pass::PointToPlane
                    : p.metric == IcpMetric::PlaneToPlane ? Pass::PlaneToPlane
                                                          : Pass::PointToPoint;
  Pose T = initial;
  NearestCache cache(src.size());
  bool failed = false;
  const double conv_rot_rad = p.convergence_rotation_deg * M_PI / 180.0;
  for (int it = 1; it <= p.max_iterations; ++it) {
    const Sums s = correspond(target, src, T, p, pass, cache, &src_normals);
    if (s.matched < min_corr || (pass != Pass::PointToPoint && s.planes < min_corr)) {
      failed = true;
      break;
    }
    const std::optional<Pose> step =
        pass == Pass::PointToPoint ? umeyamaRigid(s.moments) : planeMetricStep(s, T, p);
    if (!step) {
      failed = true;
      break;
    }
    T = applyStep(*step, T, pass != Pass::PointToPoint);
    res.iterations = it;
    const double dt = step->translation().norm();
    const double dr = Eigen::AngleAxisd(step->linear()).angle();
    if (dt < p.convergence_translation_m && dr < conv_rot_rad) {
      res.converged = true;
      break;
    }
  }
  res.transform = T;
  const Sums f = correspond(target, src, T, p, Pass::Final, cache);
  finalFigures(f, src.size(), res);
  if (failed || f.matched < min_corr) res.converged = false;
  return res;
}

}  // namespace

// --- IcpCloudTarget: a k-d tree over a cloud, with plane normals. -----------------------

IcpCloudTarget::IcpCloudTarget(PointCloud cloud, int normal_neighbours, bool need_normals)
    : cloud_(std::move(cloud)) {
  // The k-d tree must not see NaNs: keep the finite points (and their normals).
  bool all_finite = true;
  for (const auto& q : cloud_.points) all_finite = all_finite && q.allFinite();
  const bool normals_given = cloud_.hasNormals() && cloud_.normals.size() == cloud_.size();
  if (!all_finite || (cloud_.hasNormals() && !normals_given)) {
    PointCloud finite;
    for (std::size_t i = 0; i < cloud_.size(); ++i) {
      if (!cloud_.points[i].allFinite()) continue;
      finite.points.push_back(cloud_.points[i]);
      if (normals_given) finite.normals.push_back(cloud_.normals[i]);
    }
    cloud_ = std::move(finite);
  }
  nearest_ = std::make_unique<NearestTree3f>(cloud_.points);
  if (!cloud_.hasNormals()) tree_ = std::make_unique<KdTree3f>(cloud_.points);
  const int k = std::clamp(normal_neighbours, 4, kMaxNormalNeighbours);
  if (cloud_.hasNormals()) {
    normals_ = cloud_.normals;
    valid_.assign(cloud_.size(), 1);
    for (std::size_t i = 0; i < cloud_.size(); ++i)
      valid_[i] = normals_[i].allFinite() && normals_[i].squaredNorm() > 0.5f;
  } else if (need_normals) {
    // Estimated on first use and cached (state 0 = not yet, 2 = plane, 3 = none): an ICP
    // against a large target touches a small part of it.
    normals_.resize(cloud_.size());
    valid_.assign(cloud_.size(), 0);
    lazy_ = true;
  }
  k_ = k;
}

IcpCloudTarget::~IcpCloudTarget() = default;

bool IcpCloudTarget::nearest(const Eigen::Vector3f& q, float r, Eigen::Vector3f* pt,
                             std::uint32_t* id) const {
  float d2 = 0;
  if (!nearest_->nearest(q, r, id, &d2)) return false;
  *pt = cloud_.points[*id];
  return true;
}

int IcpCloudTarget::within(const Eigen::Vector3f& q, float r, Eigen::Vector3f* pts,
                           std::uint32_t* ids, int capacity) const {
  const int n = nearest_->within(q, r, ids, capacity);
  for (int k = 0; k < std::min(n, capacity); ++k) pts[k] = cloud_.points[ids[k]];
  return n;
}

bool IcpCloudTarget::normal(std::uint32_t i, Eigen::Vector3f* n) const {
  if (lazy_)
    return cachedNormal(valid_[i], normals_[i], n,
                        [&](Eigen::Vector3f* nrm) { return estimateNormal(i, k_, nrm); });
  if (!normals_.empty()) {
    *n = normals_[i];
    return valid_[i] != 0;
  }
  return estimateNormal(i, k_, n);  // only for the final degeneracy pass
}

bool IcpCloudTarget::estimateNormal(std::uint32_t i, int k, Eigen::Vector3f* n) const {
  std::uint32_t idx[kMaxNormalNeighbours];
  float d2[kMaxNormalNeighbours];
  Eigen::Vector3f pts[kMaxNormalNeighbours];
  const int found = tree_->knn(cloud_.points[i], k, idx, d2);
  for (int j = 0; j < found; ++j) pts[j] = cloud_.points[idx[j]];
  return planeNormalPca(pts, found, n);
}

IcpResult icp(const VoxelMap& target, const PointCloud& source, const Pose& initial,
              const IcpParams& p) {
  return runIcp(MapTarget(target), source, initial, p);
}

IcpResult icp(const IcpCloudTarget& target, const PointCloud& source, const Pose& initial,
              const IcpParams& p) {
  return runIcp(target, source, initial, p);
}

IcpResult icp(const PointCloud& target, const PointCloud& source, const Pose& initial,
              const IcpParams& p) {
  const IcpCloudTarget t(target, p.normal_neighbours, p.metric != IcpMetric::PointToPoint);
  return runIcp(t, source, initial, p);
}

}  // namespace wl
