#include "core/mapping/coarse_alignment.hpp"

#include <algorithm>

namespace wl {

CoarseResult coarseAlignment(const IcpCloudTarget& target, const PointCloud& coarse_scan,
                             const Pose& start, const MotionPrediction& prediction,
                             const CoarseParams& p, const IcpParams& fine_icp,
                             double fine_bound_m) {
  CoarseResult out;
  out.pose = start;
  double r0 = prediction.correspondence_m;
  if (p.correspondence_m > 0) r0 = std::max(r0, p.correspondence_m);
  const double r_end = std::max(fine_bound_m, 2.0 * p.map_cell_m);
  for (double rb = r0;; rb *= 0.5) {
    IcpParams cp = fine_icp;
    cp.max_correspondence_m = std::max(rb, r_end);
    cp.max_iterations = p.iterations;
    cp.metric = p.metric;
    // Huber keeps the far matches' pull (a redescending Cauchy would drop them and shrink
    // the basin); its scale follows the bound. Point rows where the target has no plane
    // (pillars, posts).
    cp.kernel = RobustKernel::Huber;
    cp.kernel_scale_m = std::max(fine_icp.kernel_scale_m, 0.25 * cp.max_correspondence_m);
    cp.point_fallback = true;
    if (prediction.have_velocity && p.prior_sigma_m > 0) {
      cp.prior_sigma_m = p.prior_sigma_m;
      cp.prior_translation = prediction.predicted.translation();
    }
    const IcpResult res = icp(target, coarse_scan, out.pose, cp);
    out.iterations += res.iterations;
    if (!res.converged && res.iterations < cp.max_iterations) {
      out.lost = true;  // too few matches or a degenerate step: keep the last guess
      break;
    }
    out.pose = res.transform;
    if (rb <= r_end) break;
  }
  return out;
}

}  // namespace wl
