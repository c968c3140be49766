#pragma once
// Pose-graph optimisation on SE(3): nodes are sensor poses, edges relative-pose
// measurements Z_ij ~ T_i^-1 T_j with an information matrix (Kuemmerle et al. 2011, g2o's
// formulation). Error e_ij = log(Z_ij^-1 T_i^-1 T_j) as a twist (rotation, translation);
// right-multiplied increments T <- T exp(xi); Gauss-Newton with Levenberg damping on the
// sparse normal equations; a robust Cauchy weight per edge, and edges whose error stays
// gross are switched off (a wrong loop closure must not bend the trajectory). Node 0 is
// held fixed (it defines the map frame).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/geometry/pose.hpp"

namespace wl {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct PoseGraphEdge {
  std::size_t i = 0, j = 0;
  Pose measured = Pose::Identity();             // Z_ij: pose of node j in node i's frame
  Matrix6d information = Matrix6d::Identity();  // in twist coordinates (rotation, translation) of j
};

struct PoseGraphOptions {
  int max_iterations = 30;
  double damping = 1e-6;  // Levenberg damping, times the diagonal
  // Cauchy scale on sqrt(e^T Omega e): edges beyond it count less and less.
  double robust_scale = 3.0;
  // After convergence, edges whose sqrt(e^T Omega e) exceeds the larger of this and
  // outlier_median_factor times the median over the edges are switched off and the graph
  // optimised again (at most outlier_rounds times). Relative to the median: under the
  // Cauchy weight a wrong closure bends the chain a little instead of being ignored, so its
  // error ends large against the others' without reaching a fixed threshold.
  double outlier_threshold = 5.0;
  double outlier_median_factor = 4.0;
  int outlier_rounds = 3;
  double convergence_step = 1e-7;  // stop when the largest increment is below this
};

struct PoseGraphResult {
  std::vector<Pose> poses;
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;  // sum of e^T Omega e over active edges
  std::vector<bool> active;                 // per edge: kept (not an outlier)
  std::size_t outliers = 0;
};

// The error twist of one edge at the given poses.
Vector6d poseGraphError(const Pose& Ti, const Pose& Tj, const Pose& measured);

PoseGraphResult optimisePoseGraph(const std::vector<Pose>& initial,
                                  const std::vector<PoseGraphEdge>& edges,
                                  const PoseGraphOptions& options = {});

}  // namespace wl
