#include "core/mapping/rejection_policy.hpp"

#include <algorithm>

namespace wl {
namespace {

// high_residual: the median over this many kept registrations, and at most this many
// rejections in a row (measured on 4 seeds each of the 60 s platform and boat: 3 in a row
// let a platform run drift to 0.55 %, 5 and 10 give the same results); after that the
// view itself has changed and the old level no longer applies.
constexpr std::size_t kWindow = 5;
constexpr int kMaxResidualRejections = 5;
// Doubtful (retried at a shorter gap when possible): a residual this many times the recent
// median, or an overlap below this share of it.
constexpr double kDoubtResidualRatio = 1.6;
constexpr double kDoubtOverlapShare = 0.75;
constexpr std::size_t kMinCorrespondences = 10;
// A result this many times beyond the motion bound is rejected whatever its fit (at 10 Hz
// the bound is ~0.32 m: a lock 1 m away in 0.1 s is a wrong one, not a correction).
constexpr double kBeyondBoundFactor = 3.0;

double medianOfLast(const std::vector<double>& v) {
  if (v.empty()) return 0;
  const std::size_t n = std::min(v.size(), kWindow);
  std::vector<double> last(v.end() - static_cast<std::ptrdiff_t>(n), v.end());
  std::nth_element(last.begin(), last.begin() + n / 2, last.end());
  return last[n / 2];
}

}  // namespace

double RejectionPolicy::recentResidualM() const { return medianOfLast(residuals_m_); }
double RejectionPolicy::recentOverlap() const { return medianOfLast(overlaps_); }
double RejectionPolicy::recentOverlapPoints() const { return medianOfLast(overlap_points_); }

namespace {

double overlapPoints(const IcpResult& r) {
  return r.overlap * static_cast<double>(r.source_points);
}

}  // namespace

Verdict RejectionPolicy::judge(const FineResult& fine, const Pose& correction,
                               const MotionPrediction& prediction,
                               const AttitudeSearchResult* attitude,
                               const std::function<double()>& best_in_bound_overlap) {
  Verdict v;
  const IcpResult& res = fine.icp;
  const double moved_m = correction.translation().norm();
  const double moved_deg = rotationAngleDeg(correction.linear());
  const bool full_window = residuals_m_.size() >= kWindow;
  // Less of the scan on the map than recently: both as a share of the scan and as a
  // number of points. A view that grows (approaching a structure, a new side coming into
  // sight) lowers the share while as many points as before still lie on the map; a lock
  // on the wrong place lowers both.
  auto less_on_map = [&](double share) {
    return res.overlap < share * recentOverlap() &&
           overlapPoints(res) < share * recentOverlapPoints();
  };
  if (fine.failed || res.correspondences < kMinCorrespondences) {
    v.status = ScanStatus::NotConverged;
  } else if (res.goodness < p_.min_goodness) {
    v.status = ScanStatus::LowGoodness;
  } else if (moved_m > p_.max_jump_m || moved_deg > p_.max_rotation_deg) {
    v.status = ScanStatus::ImplausibleJump;
  } else if (full_window && less_on_map(p_.min_overlap_share)) {
    v.status = ScanStatus::LowOverlap;
  } else if (p_.max_residual_ratio > 0 && full_window &&
             residual_rejections_ < kMaxResidualRejections &&
             res.residual_rmse_m > p_.max_residual_ratio * recentResidualM()) {
    v.status = ScanStatus::HighResidual;
    ++residual_rejections_;
    return v;
  } else if (moved_m > prediction.correspondence_m) {
    // Beyond what the vehicle can move since the last pose: kept only on a clearly better
    // fit than the best one within the bound (a small or one-sided view lets ICP slide
    // along the direction it does not constrain, and the fit barely changes as it does).
    // Far beyond it (kBeyondBoundFactor times), no fit makes it plausible, and neither does
    // one that has not converged: an ICP still moving when it stopped is sliding.
    v.beyond_bound = true;
    if (moved_m > kBeyondBoundFactor * prediction.correspondence_m || !res.converged ||
        !(res.overlap > best_in_bound_overlap() + p_.beyond_bound_overlap_gain))
      v.status = ScanStatus::BeyondMotionBound;
  }
  if (v.status != ScanStatus::Used) return v;
  // Doubtful: the attitude may lie beyond the searched range, or the fit is clearly worse
  // than the recent registrations' (a lock on the wrong part of the structure).
  if (attitude && attitude->at_edge) v.doubtful = true;
  if (full_window && res.residual_rmse_m > kDoubtResidualRatio * recentResidualM())
    v.doubtful = true;
  if (full_window && less_on_map(kDoubtOverlapShare)) v.doubtful = true;
  if (v.beyond_bound) v.doubtful = true;
  return v;
}

void RejectionPolicy::accepted(const IcpResult& r, bool doubtful, bool enters_map) {
  const bool view_changed =
      residual_rejections_ >= kMaxResidualRejections || (doubtful && enters_map);
  residual_rejections_ = 0;
  if (view_changed) {
    residuals_m_.clear();
    overlaps_.clear();
    overlap_points_.clear();
  } else if (doubtful) {
    return;
  }
  residuals_m_.push_back(r.residual_rmse_m);
  overlaps_.push_back(r.overlap);
  overlap_points_.push_back(overlapPoints(r));
  if (residuals_m_.size() > 4 * kWindow) {
    residuals_m_.erase(residuals_m_.begin(), residuals_m_.end() - kWindow);
    overlaps_.erase(overlaps_.begin(), overlaps_.end() - kWindow);
    overlap_points_.erase(overlap_points_.begin(), overlap_points_.end() - kWindow);
  }
}

}  // namespace wl
