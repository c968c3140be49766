#pragma once
// How well a registration constrains the pose: the point-to-plane Gauss-Newton Hessian
// sum J^T J of the final correspondences (J = [(p x m)^T, m^T], m the target normal in the
// source frame, rotation first), scaled to an information matrix. Neighbouring LiDAR
// points' residuals are not independent (the sub-sampling pattern and the normal errors
// are shared), so the Hessian of N points is taken as worth that of kEffectivePoints
// independent ones with the residual's own variance (docs/registration.md "Offline
// refinement"): a direction no surface constrains (along a long wall) keeps ~0 information.
#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/registration/pose_graph.hpp"

namespace wl {

class IcpCloudTarget;

struct RegistrationInformation {
  Matrix6d information = Matrix6d::Zero();  // twist (rotation, translation) of the source pose
  std::size_t correspondences = 0;          // matches with a target plane
  double residual_rms_m = 0;                // their point-to-plane RMS
};

// source registered to target by T (p_target = T p_source), matches within max_distance_m.
// min_sigma_m: floor of the residual's standard deviation (the range noise).
RegistrationInformation registrationInformation(const IcpCloudTarget& target,
                                                const PointCloud& source, const Pose& T,
                                                double max_distance_m, double min_sigma_m = 0.02);

}  // namespace wl
