#include "core/mapping/fine_alignment.hpp"

#include <algorithm>

namespace wl {
namespace {

bool stoppedEarly(const IcpResult& r, const IcpParams& p) {
  return !r.converged && r.iterations < p.max_iterations;
}

// Screened on every 8th scan point with at most 15 iterations (as accurate as whole-scan
// hypotheses on the jetty at a fifth of their cost).
constexpr std::size_t kScreenStride = 8;
constexpr int kScreenIterations = 15;
// A hypothesis that ends with this much more of the screened points within the overlap
// distance is refined with the whole scan, and must then beat the first result by
// kRefinedGain of the scan (ties keep the first).
constexpr double kScreenGain = 0.02;
constexpr double kRefinedGain = 0.01;
// The second opinion runs where the start can be this far off (the motion model's bound:
// not at the sensor's rate, 1.5 cm at 10 Hz, where both metrics start in the same basin),
// and replaces the first result when it has this much more of the scan within the overlap
// distance. Measured on the dev missions (seeds 4-12): a gain of 0.01 let point-to-plane
// win on small views of the boat's hull, where it walks off in rotation (boat seed 11:
// ATE 0.50 % -> 1.15 %); 0.05 missed the jetty's wrong plane-to-plane minimum at 37 s of
// tests/mapping/test_along_track (gain 0.049 there).
constexpr double kSecondOpinionBoundM = 0.1;
constexpr double kSecondOpinionGain = 0.03;

}  // namespace

double fineBound(const MotionPrediction& prediction, const FineParams& p) {
  return p.correspondence_m > 0 ? std::min(p.correspondence_m, prediction.correspondence_m)
                                : prediction.correspondence_m;
}

FineResult fineAlignment(const VoxelMap& target, const PointCloud& scan, const Pose& start,
                         const MotionPrediction& prediction, const FineParams& p) {
  FineResult out;
  IcpParams fine = p.icp;
  fine.max_correspondence_m = fineBound(prediction, p);
  if (p.prior_share > 0) {
    fine.prior_share = p.prior_share;
    fine.prior_translation = prediction.predicted.translation();
  }
  out.bound_m = fine.max_correspondence_m;
  out.icp = icp(target, scan, start, fine);
  out.iterations = out.icp.iterations;
  out.failed = stoppedEarly(out.icp, fine);
  // Plane-to-plane over a long gap: point-to-plane from the same start as a second
  // opinion, kept when it explains clearly more of the scan. Where the scan's own planes
  // are poor (a view of the jetty's pillars and beam ends at 0.18 m sampling), generalized
  // ICP's minimum itself can lie 0.3 m along the track from point-to-plane's, with 0.61
  // of the points within the overlap distance against 0.75 (tests/mapping/
  // test_along_track); the next scans then align with the shifted map.
  if (fine.metric == IcpMetric::PlaneToPlane && prediction.motion_bound_m >= kSecondOpinionBoundM) {
    IcpParams plane = fine;
    plane.metric = IcpMetric::PointToPlane;
    const IcpResult second = icp(target, scan, start, plane);
    out.iterations += second.iterations;
    if (!stoppedEarly(second, plane) &&
        (out.failed || second.overlap > out.icp.overlap + kSecondOpinionGain)) {
      out.icp = second;
      out.failed = false;
      out.second_opinion = true;
    }
  }
  // Only when the motion model's own bound lets the start be half the hypothesis' distance
  // off (at 10 Hz it is 1.5 cm), with a direction of travel.
  if (out.failed || !prediction.have_velocity || !(p.hypothesis_m > 0) ||
      prediction.motion_bound_m < 0.5 * p.hypothesis_m || prediction.along.isZero())
    return out;
  IcpParams screen_p = fine;
  screen_p.max_iterations = std::min(fine.max_iterations, kScreenIterations);
  PointCloud thin;
  for (std::size_t k = 0; k < scan.size(); k += kScreenStride)
    thin.points.push_back(scan.points[k]);
  const IcpResult here = icp(target, thin, out.icp.transform, fine);
  for (const int sign : {-1, 1}) {
    Pose from = out.icp.transform;
    from.translation() += sign * p.hypothesis_m * prediction.along;
    const IcpResult screen = icp(target, thin, from, screen_p);
    out.iterations += screen.iterations;
    if (!(screen.overlap > here.overlap + kScreenGain)) continue;
    const IcpResult alt = icp(target, scan, screen.transform, fine);
    out.iterations += alt.iterations;
    if (!stoppedEarly(alt, fine) && alt.overlap > out.icp.overlap + kRefinedGain) {
      out.icp = alt;
      out.hypothesis = sign;
    }
  }
  return out;
}

}  // namespace wl
