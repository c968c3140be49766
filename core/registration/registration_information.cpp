#include "core/registration/registration_information.hpp"

#include <algorithm>
#include <cmath>

#include "core/registration/icp.hpp"

namespace wl {
namespace {
constexpr double kEffectivePoints = 100.0;
}

RegistrationInformation registrationInformation(const IcpCloudTarget& target,
                                                const PointCloud& source, const Pose& T,
                                                double max_distance_m, double min_sigma_m) {
  RegistrationInformation out;
  Matrix6d H = Matrix6d::Zero();
  double r2 = 0;
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const Eigen::Matrix3d Rt = T.linear().transpose();
  const float bound = static_cast<float>(max_distance_m);
  for (const Eigen::Vector3f& p : source.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3f q = R * p + t;
    Eigen::Vector3f m;
    std::uint32_t id = 0;
    if (!target.nearest(q, bound, &m, &id)) continue;
    Eigen::Vector3f nf;
    if (!target.normal(id, &nf)) continue;
    const Eigen::Vector3d n = Rt * nf.cast<double>();  // the normal in the source frame
    const Eigen::Vector3d pd = p.cast<double>();
    Vector6d J;
    J.head<3>() = pd.cross(n);
    J.tail<3>() = n;
    H.noalias() += J * J.transpose();
    const double r = nf.dot(q - m);
    r2 += r * r;
    ++out.correspondences;
  }
  if (out.correspondences == 0) return out;
  const double n = static_cast<double>(out.correspondences);
  out.residual_rms_m = std::sqrt(r2 / n);
  const double sigma = std::max(out.residual_rms_m, min_sigma_m);
  out.information = H * (std::min(kEffectivePoints, n) / n) / (sigma * sigma);
  return out;
}

}  // namespace wl
