#pragma once
// The per-iteration solvers of ICP and the local-plane fit they need. Each takes sums
// accumulated over the correspondences (so the sums can be reduced in parallel).
#include <Eigen/Core>
#include <optional>

#include "core/geometry/pose.hpp"

namespace wl {

// Weighted moments of correspondences (p = transformed source point, q = target point).
struct PairMoments {
  double w = 0;                                  // sum of weights
  Eigen::Vector3d p = Eigen::Vector3d::Zero();   // sum w p
  Eigen::Vector3d q = Eigen::Vector3d::Zero();   // sum w q
  Eigen::Matrix3d pq = Eigen::Matrix3d::Zero();  // sum w p q^T
  void add(const Eigen::Vector3d& pi, const Eigen::Vector3d& qi, double wi) {
    w += wi;
    p += wi * pi;
    q += wi * qi;
    pq.noalias() += wi * pi * qi.transpose();
  }
  void merge(const PairMoments& o) {
    w += o.w;
    p += o.p;
    q += o.q;
    pq += o.pq;
  }
};

// Closed-form minimiser of sum w ||q - (R p + t)||^2 (Eq. (1) with fixed w_kl): Horn /
// Umeyama via the SVD of the cross-covariance, reflection excluded. nullopt when the
// weights vanish.
std::optional<Pose> umeyamaRigid(const PairMoments& m);

// Gauss-Newton step of a 6-DoF least-squares problem with left-multiplied increment
// xi = (omega, v): solves H xi = -g and returns exp(xi) as a pose (nullopt if H is singular).
std::optional<Pose> gaussNewtonStep(const Eigen::Matrix<double, 6, 6>& H,
                                    const Eigen::Matrix<double, 6, 1>& g);

// SE(3) exponential (rotation by Rodrigues, translation by the left Jacobian).
Pose se3Exp(const Eigen::Matrix<double, 6, 1>& xi);

// Plane normal of points by PCA (eigenvector of the smallest covariance eigenvalue). False
// when there are fewer than 4 points, they are line-like (middle eigenvalue below 0.1 of
// the largest: e.g. one LiDAR ring) or not planar (smallest above 0.05 of the middle).
bool planeNormalPca(const Eigen::Vector3f* points, int count, Eigen::Vector3f* normal);

// Smallest / largest eigenvalue of the translational block of the point-to-plane Hessian
// (sum of n n^T over the correspondences): near 0 when some direction of translation is
// constrained by no surface (a corridor, one long quay wall). weakest_axis: its direction.
double translationDegeneracy(const Eigen::Matrix<double, 6, 6>& H, Eigen::Vector3d* weakest_axis);

// Smallest / largest eigenvalue of the full point-to-plane Hessian H (accumulated with
// J = [p x n; n] at raw coordinates), after re-expressing rotations about the centroid c
// of the matched source points and scaling them by the RMS radius L about c, so rotation
// and translation blocks have the same units (m^2 per point).
double degeneracyRatio(const Eigen::Matrix<double, 6, 6>& H, const Eigen::Vector3d& c, double L);

}  // namespace wl
