#include "core/registration/pose_graph.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "core/registration/rigid_solvers.hpp"

namespace wl {
namespace {

// Adjoint of T on twists ordered (rotation, translation).
Matrix6d adjoint(const Pose& T) {
  Matrix6d A = Matrix6d::Zero();
  const Eigen::Matrix3d R = T.linear();
  A.topLeftCorner<3, 3>() = R;
  A.bottomRightCorner<3, 3>() = R;
  A.bottomLeftCorner<3, 3>() = skew(T.translation()) * R;
  return A;
}

double cauchyWeight(double chi, double scale) {
  return 1.0 / (1.0 + (chi * chi) / (scale * scale));
}

}  // namespace

Vector6d poseGraphError(const Pose& Ti, const Pose& Tj, const Pose& measured) {
  const Pose E = measured.inverse() * Ti.inverse() * Tj;
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(E.linear()));
  Vector6d e;
  e.head<3>() = aa.angle() * aa.axis();
  e.tail<3>() = E.translation();
  return e;
}

namespace {

// Sum of chi^2 over the active edges (Cauchy-weighted when robust).
double graphCost(const std::vector<Pose>& poses, const std::vector<PoseGraphEdge>& edges,
                 const std::vector<bool>& active, double robust_scale, bool robust) {
  double c = 0;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (!active[k]) continue;
    const Vector6d e = poseGraphError(poses[edges[k].i], poses[edges[k].j], edges[k].measured);
    const double chi2 = e.dot(edges[k].information * e);
    c += robust ? cauchyWeight(std::sqrt(chi2), robust_scale) * chi2 : chi2;
  }
  return c;
}

// One damped Gauss-Newton step of the robust problem: the sparse normal equations of
// the active edges, node 0 held by a stiff prior. False when the solve fails.
bool gaussNewtonIteration(std::vector<Pose>& poses, const std::vector<PoseGraphEdge>& edges,
                          const std::vector<bool>& active, const PoseGraphOptions& o,
                          double* step_norm) {
  const std::size_t n = poses.size();
  const int dim = static_cast<int>(6 * n);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(edges.size() * 4 * 36 + 6);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(dim);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (!active[k]) continue;
    const PoseGraphEdge& ed = edges[k];
    const Pose& Ti = poses[ed.i];
    const Pose& Tj = poses[ed.j];
    const Vector6d e = poseGraphError(Ti, Tj, ed.measured);
    const double w = cauchyWeight(std::sqrt(e.dot(ed.information * e)), o.robust_scale);
    // First-order Jacobians of e with right increments: d e / d xi_j = I and
    // d e / d xi_i = -Ad((T_i^-1 T_j)^-1) (the inverse right Jacobian taken as I).
    const Matrix6d Jj = Matrix6d::Identity();
    const Matrix6d Ji = -adjoint((Ti.inverse() * Tj).inverse());
    const Matrix6d Om = w * ed.information;
    const Matrix6d Hii = Ji.transpose() * Om * Ji, Hjj = Jj.transpose() * Om * Jj,
                   Hij = Ji.transpose() * Om * Jj;
    const int bi = static_cast<int>(6 * ed.i), bj = static_cast<int>(6 * ed.j);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        trip.emplace_back(bi + r, bi + c, Hii(r, c));
        trip.emplace_back(bj + r, bj + c, Hjj(r, c));
        trip.emplace_back(bi + r, bj + c, Hij(r, c));
        trip.emplace_back(bj + r, bi + c, Hij(c, r));
      }
    b.segment<6>(bi) += Ji.transpose() * Om * e;
    b.segment<6>(bj) += Jj.transpose() * Om * e;
  }
  Eigen::SparseMatrix<double> H(dim, dim);
  H.setFromTriplets(trip.begin(), trip.end());
  // Node 0 fixed by a stiff prior; Levenberg damping on the diagonal.
  for (int d = 0; d < dim; ++d) {
    const double diag = H.coeff(d, d);
    H.coeffRef(d, d) += (d < 6 ? 1e12 : 0.0) + o.damping * diag + 1e-12;
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(H);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::VectorXd dx = solver.solve(-b);
  if (solver.info() != Eigen::Success || !dx.allFinite()) return false;
  for (std::size_t k = 1; k < n; ++k)
    poses[k] = poses[k] * se3Exp(dx.segment<6>(static_cast<int>(6 * k)));
  *step_norm = dx.lpNorm<Eigen::Infinity>();
  return true;
}

// Switches off the gross outliers among the active edges: chi above the larger of
// outlier_threshold and outlier_median_factor times the median. Returns how many.
std::size_t switchOffOutliers(const std::vector<Pose>& poses,
                              const std::vector<PoseGraphEdge>& edges, std::vector<bool>& active,
                              const PoseGraphOptions& o) {
  std::vector<double> chi(edges.size(), 0.0), active_chi;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (!active[k]) continue;
    const Vector6d e = poseGraphError(poses[edges[k].i], poses[edges[k].j], edges[k].measured);
    chi[k] = std::sqrt(e.dot(edges[k].information * e));
    active_chi.push_back(chi[k]);
  }
  std::nth_element(active_chi.begin(), active_chi.begin() + active_chi.size() / 2,
                   active_chi.end());
  const double limit =
      std::max(o.outlier_threshold, o.outlier_median_factor * active_chi[active_chi.size() / 2]);
  std::size_t switched = 0;
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (active[k] && chi[k] > limit) {
      active[k] = false;
      ++switched;
    }
  return switched;
}

}  // namespace

PoseGraphResult optimisePoseGraph(const std::vector<Pose>& initial,
                                  const std::vector<PoseGraphEdge>& edges,
                                  const PoseGraphOptions& o) {
  PoseGraphResult out;
  out.poses = initial;
  out.active.assign(edges.size(), true);
  if (initial.size() < 2 || edges.empty()) return out;
  out.initial_cost = graphCost(out.poses, edges, out.active, o.robust_scale, false);
  for (int round = 0; round <= o.outlier_rounds; ++round) {
    for (int it = 0; it < o.max_iterations; ++it) {
      double step = 0;
      if (!gaussNewtonIteration(out.poses, edges, out.active, o, &step)) break;
      ++out.iterations;
      if (step < o.convergence_step) break;
    }
    if (round == o.outlier_rounds) break;
    // Switch off gross outliers and optimise again.
    const std::size_t switched = switchOffOutliers(out.poses, edges, out.active, o);
    out.outliers += switched;
    if (switched == 0) break;
  }
  out.final_cost = graphCost(out.poses, edges, out.active, o.robust_scale, false);
  return out;
}

}  // namespace wl
