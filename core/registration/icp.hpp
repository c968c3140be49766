#pragma once
// ICP minimising Eq. (1) of the seed paper (Besl & McKay 1992):
//   E(R, b) = sum_k sum_l w_kl || m_k - (R d_l + b) ||^2,
// with w_kl = 1 when the target point m_k is the closest to the transformed source point
// d_l within a bound (max_correspondence_m, which the pipeline derives from the vehicle's
// maximum speed times the scan interval) and 0 otherwise. Point-to-point is solved in
// closed form per iteration (Horn/Umeyama, SVD); point-to-plane by Gauss-Newton on
// normals estimated by local PCA on the target; robust kernels by IRLS.
// The result is a struct; nothing throws on bad data (empty, tiny or NaN input gives
// converged = false). See docs/registration.md for the exact figure definitions.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"

namespace wl {

class VoxelMap;
class KdTree3f;
class NearestTree3f;

// PlaneToPlane: generalized ICP (Segal, Haehnel and Thrun 2009) with plane covariances
// from the normals of both clouds (eigenvalues gicp_epsilon, 1, 1 where a local plane
// exists, isotropic where not): matches whose surfaces disagree weigh little, which keeps
// non-overlapping parts and edges from biasing the pose.
enum class IcpMetric { PointToPoint, PointToPlane, PlaneToPlane };
enum class RobustKernel { None, Huber, Cauchy };

struct IcpParams {
  int max_iterations = 50;            // 0: no update, only the result figures at the initial pose
  double max_correspondence_m = 1.0;  // w_kl = 0 beyond this distance (Eq. (1))
  double convergence_translation_m = 1e-4;  // stop when an update moves less than this...
  double convergence_rotation_deg = 1e-3;   // ...and rotates less than this
  IcpMetric metric = IcpMetric::PointToPoint;
  RobustKernel kernel = RobustKernel::None;
  double kernel_scale_m = 0.1;      // Huber/Cauchy scale k
  double overlap_distance_m = 0.1;  // overlap counts residuals <= min(this, bound)
  int min_correspondences = 10;     // fewer: the registration fails
  int normal_neighbours = 20;       // k of the PCA normals (PointCloud target)
  // Point-to-plane: Levenberg-Marquardt damping (H + damping diag(H)) and the largest
  // rotation one iteration may apply (larger steps are scaled down, as is a translation
  // over half the bound).
  double damping = 0.01;
  // Point-to-plane: matches whose target has no reliable plane add point-to-point rows
  // instead of being left out.
  bool point_fallback = false;
  // Point-to-plane: a Gaussian prior of this sigma on the sensor position (the pose's
  // translation) around prior_translation (0: none).
  double prior_sigma_m = 0;
  Eigen::Vector3d prior_translation = Eigen::Vector3d::Zero();
  // Point-to-plane and plane-to-plane: the same prior around prior_translation with a
  // weight of this share of the strongest translational constraint of the iteration's
  // matches (the largest eigenvalue of their Hessian's translation block; 0: none). It
  // holds prior_translation along a direction the view constrains less than this share of
  // its best one (Zhang, Kaess and Singh 2016: on a degenerate view ICP slides along the
  // free direction on noise), and barely moves a constrained one.
  double prior_share = 0;
  double max_step_deg = 3.0;
  // PlaneToPlane: the covariances' smallest eigenvalue (relative to the in-plane ones) and
  // the source neighbours of its PCA normals.
  double gicp_epsilon = 1e-3;
  int source_neighbours = 12;
};

struct IcpResult {
  Pose transform = Pose::Identity();  // source -> target frame (p_target = T p_source)
  bool converged = false;
  int iterations = 0;
  double residual_rmse_m = 0;  // RMS distance of the final correspondences
  double goodness = 0;         // Blanco-Claraco 2009: share of source points matched
  double overlap = 0;          // share of source points with residual <= overlap distance
  // Degeneracy of the final correspondences, from the point-to-plane Hessian at the final
  // pose (computed for every metric): smallest / largest eigenvalue of its translational
  // block sum(n n^T) (0 = a direction of translation no surface constrains, 1 = isotropic).
  double degeneracy = 0;
  Eigen::Vector3d degenerate_axis = Eigen::Vector3d::Zero();  // its weakest direction (unit)
  // The same ratio over all 6 DoF, rotations about the matched centroid scaled by the RMS
  // radius (m), so rotation and translation share units.
  double degeneracy_6dof = 0;
  std::size_t correspondences = 0;
  std::size_t source_points = 0;  // finite source points used
};

// A plain cloud prepared as an ICP target once (k-d tree; PCA normals from the
// normal_neighbours nearest points when need_normals and the cloud has none), so several
// ICP calls (a coarse-to-fine schedule) share the build. Non-finite points are dropped.
class IcpCloudTarget {
 public:
  IcpCloudTarget(PointCloud cloud, int normal_neighbours = 20, bool need_normals = true);
  ~IcpCloudTarget();
  IcpCloudTarget(const IcpCloudTarget&) = delete;
  IcpCloudTarget& operator=(const IcpCloudTarget&) = delete;
  bool empty() const { return cloud_.empty(); }
  std::size_t size() const { return cloud_.size(); }
  const PointCloud& cloud() const { return cloud_; }
  // Nearest target point within r (thread-safe).
  bool nearest(const Eigen::Vector3f& q, float r, Eigen::Vector3f* pt, std::uint32_t* id) const;
  // Every target point within r (inclusive): up to capacity points and ids, returns how
  // many there are or capacity + 1 when there are more (thread-safe).
  int within(const Eigen::Vector3f& q, float r, Eigen::Vector3f* pts, std::uint32_t* ids,
             int capacity) const;
  // Plane normal at target point i; false where the neighbourhood is no reliable plane.
  bool normal(std::uint32_t i, Eigen::Vector3f* n) const;

 private:
  bool estimateNormal(std::uint32_t i, int k, Eigen::Vector3f* n) const;
  PointCloud cloud_;
  std::unique_ptr<NearestTree3f> nearest_;  // correspondences
  std::unique_ptr<KdTree3f> tree_;          // k nearest of the PCA normals (none if given)
  int k_ = 20;
  mutable std::vector<Eigen::Vector3f> normals_;
  mutable std::vector<std::uint8_t> valid_;  // eager: 0/1; lazy: 0 unknown, 1 busy, 2 plane, 3 none
  bool lazy_ = false;
};

// Registers source (points in its own frame) to the map, starting from initial.
IcpResult icp(const VoxelMap& target, const PointCloud& source, const Pose& initial,
              const IcpParams& p);
// Same, against a plain cloud: builds a k-d tree once (core/spatial; PCA normals too when
// the metric needs them and target has none).
IcpResult icp(const PointCloud& target, const PointCloud& source, const Pose& initial,
              const IcpParams& p);
IcpResult icp(const IcpCloudTarget& target, const PointCloud& source, const Pose& initial,
              const IcpParams& p);

}  // namespace wl
