#include "core/registration/rigid_solvers.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>

namespace wl {

std::optional<Pose> umeyamaRigid(const PairMoments& m) {
  if (!(m.w > 0)) return std::nullopt;
  const Eigen::Vector3d pm = m.p / m.w, qm = m.q / m.w;
  // Cross-covariance sum w (p - pm)(q - qm)^T.
  const Eigen::Matrix3d S = m.pq / m.w - pm * qm.transpose();
  if (!S.allFinite()) return std::nullopt;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((V * U.transpose()).determinant() < 0) D(2, 2) = -1;  // no reflections (Umeyama 1991)
  Pose T = Pose::Identity();
  T.linear() = V * D * U.transpose();
  T.translation() = qm - T.linear() * pm;
  return T;
}

Pose se3Exp(const Eigen::Matrix<double, 6, 1>& xi) {
  const Eigen::Vector3d w = xi.head<3>(), v = xi.tail<3>();
  const double th = w.norm();
  const Eigen::Matrix3d W = skew(w);
  Eigen::Matrix3d R, J;
  if (th < 1e-10) {
    R = Eigen::Matrix3d::Identity() + W;
    J = Eigen::Matrix3d::Identity() + 0.5 * W;
  } else {
    const double a = std::sin(th) / th, b = (1 - std::cos(th)) / (th * th),
                 c = (th - std::sin(th)) / (th * th * th);
    R = Eigen::Matrix3d::Identity() + a * W + b * W * W;
    J = Eigen::Matrix3d::Identity() + b * W + c * W * W;
  }
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = J * v;
  return T;
}

std::optional<Pose> gaussNewtonStep(const Eigen::Matrix<double, 6, 6>& H,
                                    const Eigen::Matrix<double, 6, 1>& g) {
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(H);
  if (ldlt.info() != Eigen::Success) return std::nullopt;
  const Eigen::Matrix<double, 6, 1> xi = ldlt.solve(-g);
  if (!xi.allFinite()) return std::nullopt;
  return se3Exp(xi);
}

bool planeNormalPca(const Eigen::Vector3f* points, int count, Eigen::Vector3f* normal) {
  if (count < 4) return false;
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (int i = 0; i < count; ++i) mean += points[i];
  mean /= static_cast<float>(count);
  Eigen::Matrix3f C = Eigen::Matrix3f::Zero();
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3f d = points[i] - mean;
    C.noalias() += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es;
  es.computeDirect(C);
  const Eigen::Vector3f ev = es.eigenvalues();  // ascending
  // Reject line-like sets (a single LiDAR ring: the normal would be any direction across
  // the line) and non-planar ones (edges, corners, clutter). Thresholds chosen on the
  // synthetic corridor/jetty scans of tests/registration: they keep the normal error of
  // ring-sampled planes near 5 degrees (see docs/registration.md).
  constexpr float kMinLinearity = 0.1f;   // middle / largest eigenvalue
  constexpr float kMaxPlanarity = 0.05f;  // smallest / middle eigenvalue
  if (!(ev(2) > 0) || ev(1) < kMinLinearity * ev(2) || ev(0) > kMaxPlanarity * ev(1)) return false;
  *normal = es.eigenvectors().col(0).normalized();
  return normal->allFinite();
}

double translationDegeneracy(const Eigen::Matrix<double, 6, 6>& H, Eigen::Vector3d* weakest_axis) {
  const Eigen::Matrix3d Ht = H.bottomRightCorner<3, 3>();  // sum n n^T
  if (!Ht.allFinite()) return 0.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Ht);
  const Eigen::Vector3d ev = es.eigenvalues();
  if (weakest_axis) *weakest_axis = es.eigenvectors().col(0);
  if (!(ev(2) > 0)) return 0.0;
  return std::max(0.0, ev(0)) / ev(2);
}

double degeneracyRatio(const Eigen::Matrix<double, 6, 6>& H, const Eigen::Vector3d& c, double L) {
  if (!(L > 0) || !H.allFinite()) return 0.0;
  // J_c = M J with rotation part (p - c) x n / L = (p x n - c x n) / L.
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Identity();
  M.topLeftCorner<3, 3>() /= L;
  M.topRightCorner<3, 3>() = -skew(c) / L;
  const Eigen::Matrix<double, 6, 6> Hc = M * H * M.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(Hc, Eigen::EigenvaluesOnly);
  const auto& ev = es.eigenvalues();
  if (!(ev(5) > 0)) return 0.0;
  return std::max(0.0, ev(0)) / ev(5);
}

}  // namespace wl
