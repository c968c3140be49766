#include "core/mapping/online_registration.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "core/common/stopwatch.hpp"
#include "core/registration/voxel_grid.hpp"

namespace wl {
namespace {

// high_residual: the median over this many used scans, and at most this many rejections
// in a row (measured on 4 seeds each of the 60 s platform and boat: 3 in a row let a
// platform run drift to 0.55 %, 5 and 10 give the same results).
constexpr std::size_t kResidualWindow = 5;
constexpr int kMaxResidualRejections = 5;

// Waves roll and pitch the kayak by up to ~20 degrees between scans 1 s apart and it
// turns at up to 35 deg/s at the structure's ends: beyond the basin of a local ICP.
// A coarse-to-fine grid search over rotation offsets about the sensor's own axes (x, y:
// roll and pitch of the inverted LiDAR; z: yaw), at the predicted position, from each
// base hypothesis (the last rotation and the constant-velocity one), scored by the
// truncated squared distance of the coarse scan to the coarse map. Levels: steps of
// `step`, then step/2 and step/4 around the best; a few hundred candidates of ~100
// points each.
Pose attitudeSearch(const IcpCloudTarget& target, const PointCloud& coarse,
                    const std::vector<Pose>& bases, double range_deg, double yaw_range_deg,
                    double step_deg, double radius_m) {
  const float r = static_cast<float>(radius_m);
  std::vector<Eigen::Vector3f> pts;
  const std::size_t stride = std::max<std::size_t>(1, coarse.size() / 150);
  for (std::size_t i = 0; i < coarse.size(); i += stride) pts.push_back(coarse.points[i]);
  // Early exit: most candidates exceed the best score so far after a few points. A
  // candidate is dropped only once its partial sum is strictly above a score another
  // candidate reached, so the minimum (ties: the first candidate) is the same whatever
  // order the two cores take the candidates in.
  auto score = [&](const Pose& T, double bound) {
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    double acc = 0;
    for (const Eigen::Vector3f& pt : pts) {
      const Eigen::Vector3f q = R * pt + t;
      Eigen::Vector3f m;
      std::uint32_t id = 0;
      acc += target.nearest(q, r, &m, &id) ? static_cast<double>((m - q).squaredNorm())
                                           : static_cast<double>(r) * r;
      if (acc > bound) break;
    }
    return acc;
  };
  auto rotated = [](const Pose& base, const Eigen::Vector3d& abc_rad) {
    Pose c = base;
    c.linear() = base.linear() * (Eigen::AngleAxisd(abc_rad.x(), Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(abc_rad.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(abc_rad.z(), Eigen::Vector3d::UnitZ()))
                                     .toRotationMatrix();
    return c;
  };
  const double deg = M_PI / 180.0;
  std::atomic<double> bound{std::numeric_limits<double>::infinity()};
  // The best of a candidate list, scored in parallel with the shared early-exit bound.
  auto bestOf = [&](const std::vector<Pose>& cand) {
    std::vector<double> sc(cand.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cand.size(), 8),
                      [&](const tbb::blocked_range<std::size_t>& rg) {
                        for (std::size_t c = rg.begin(); c != rg.end(); ++c) {
                          sc[c] = score(cand[c], bound.load(std::memory_order_relaxed));
                          double cur = bound.load(std::memory_order_relaxed);
                          while (sc[c] < cur && !bound.compare_exchange_weak(cur, sc[c])) {
                          }
                        }
                      });
    return static_cast<std::size_t>(std::min_element(sc.begin(), sc.end()) - sc.begin());
  };
  // Level 1: the whole range from every base.
  const double step = std::max(step_deg, 0.5);
  const int n = std::max(1, static_cast<int>(std::round(range_deg / step)));
  const int ny = std::max(0, static_cast<int>(std::round(yaw_range_deg / step)));
  std::vector<Pose> cand;
  for (const Pose& base : bases)
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j)
        for (int k = -ny; k <= ny; ++k)
          cand.push_back(rotated(base, Eigen::Vector3d(i, j, k) * step * deg));
  Pose best = cand[bestOf(cand)];
  // Levels 2 and 3: the centre and its 26 neighbours at half and a quarter of the step.
  for (double h : {0.5 * step, 0.25 * step}) {
    cand.clear();
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) cand.push_back(rotated(best, Eigen::Vector3d(i, j, k) * h * deg));
    best = cand[bestOf(cand)];
  }
  return best;
}

}  // namespace

PreparedScan prepareScan(const PointCloud& raw, std::size_t index, const RegistrationParams& p) {
  PreparedScan s;
  s.index = index;
  s.t = raw.timestamp_s;
  s.points_raw = raw.size();
  PointCloud cropped;
  cropped.timestamp_s = raw.timestamp_s;
  cropped.reserve(raw.size());
  const bool inten = raw.hasIntensity();
  if (inten) cropped.intensity.reserve(raw.size());
  const float r2min = static_cast<float>(p.min_range_m * p.min_range_m);
  const float r2max = static_cast<float>(p.max_range_m * p.max_range_m);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Eigen::Vector3f& q = raw.points[i];
    if (!q.allFinite()) continue;
    const float r2 = q.squaredNorm();
    if (r2 < r2min || r2 > r2max) continue;
    cropped.points.push_back(q);
    if (inten) cropped.intensity.push_back(raw.intensity[i]);
  }
  s.points_used = cropped.size();
  if (s.points_used >= std::max<std::size_t>(p.min_points_per_scan, 1))
    s.sampled = voxelDownsample(cropped, p.cell_size_m);
  // The coarse cell halves until the coarse scan has enough points to constrain a pose
  // (a 12 m platform at 1 m cells gives a few dozen).
  constexpr std::size_t kMinCoarsePoints = 120;
  for (double c = p.coarse_cell_m; c > p.cell_size_m && !s.sampled.empty(); c *= 0.5) {
    s.coarse = voxelDownsample(s.sampled, c);
    if (s.coarse.size() >= kMinCoarsePoints) break;
  }
  if (p.coarse_cell_m > 0 && s.coarse.size() < kMinCoarsePoints) s.coarse = s.sampled;
  return s;
}

OnlineRegistration::OnlineRegistration(RegistrationParams p)
    : p_(std::move(p)),
      target_(p_.map_voxel_m, p_.map_points_per_voxel),
      coarse_map_(std::max(p_.coarse_map_cell_m, 0.01), 1),
      merged_(p_.cell_size_m) {}

OnlineRegistration::~OnlineRegistration() = default;

std::optional<Pose> OnlineRegistration::constantVelocity(double t) const {
  if (!p_.constant_velocity || trajectory_.size() < 2) return std::nullopt;
  // The motion over a span comparable to the extrapolation (the bootstrap's scans are
  // 0.1 s apart, the next one comes a whole dt later): the latest pose at least half the
  // extrapolation before the last one, else the first.
  const StampedPose& b = trajectory_.back();
  std::size_t ia = trajectory_.size() - 2;
  while (ia > 0 && b.t - trajectory_[ia].t < 0.5 * (t - b.t)) --ia;
  const StampedPose& a = trajectory_[ia];
  const double span = b.t - a.t;
  if (!(span > 1e-9)) return std::nullopt;
  // Extrapolating over long gaps (after rejections) amplifies a wrong velocity: cap it.
  const double ratio = std::clamp((t - b.t) / span, 0.0, 3.0);
  return b.pose * scaleMotion(a.pose.inverse() * b.pose, ratio);
}

Pose OnlineRegistration::predict(double t) const {
  const Pose& last = trajectory_.back().pose;
  const std::optional<Pose> cv = constantVelocity(t);
  if (!cv || p_.predict_rotation) return cv ? *cv : last;
  Pose out = last;  // the translation of the motion, not its rotation (rolling seas)
  out.translation() = cv->translation();
  return out;
}

std::vector<Pose> OnlineRegistration::predictions(double t) const {
  std::vector<Pose> out{predict(t)};
  if (const std::optional<Pose> cv = constantVelocity(t)) {
    // The other rotation hypothesis (kept vs extrapolated), same position.
    Pose other = out.front();
    other.linear() = p_.predict_rotation ? trajectory_.back().pose.linear() : cv->linear();
    out.push_back(other);
  }
  return out;
}

ScanRecord OnlineRegistration::add(const PointCloud& raw, std::size_t index) {
  return add(prepareScan(raw, index, p_));
}

ScanRecord OnlineRegistration::add(const PreparedScan& scan) {
  const auto t0 = std::chrono::steady_clock::now();
  ScanRecord r;
  r.index = scan.index;
  r.t = scan.t;
  r.points_raw = scan.points_raw;
  r.points_used = scan.points_used;
  r.points_sampled = scan.sampled.size();
  if (scan.points_used < p_.min_points_per_scan || scan.sampled.empty()) {
    r.status = ScanStatus::TooFewPoints;
    r.wall_ms = msSince(t0);
    return r;
  }
  Pose pose = Pose::Identity();
  if (!trajectory_.empty()) {
    // Sec. 4.2: the vehicle's maximum speed bounds the displacement since the last good
    // scan, hence the correspondence search. The margin covers range noise and the
    // extra displacement of far points under a small rotation.
    const double gap_s = std::max(scan.t - trajectory_.back().t, 0.0);
    const bool have_velocity = p_.constant_velocity && trajectory_.size() >= 2;
    const Pose predicted = predict(scan.t);
    double bound = p_.max_speed_mps * gap_s;
    if (have_velocity) bound = std::min(bound, p_.max_accel_mps2 * gap_s * gap_s);
    IcpParams ip = p_.icp;
    ip.max_correspondence_m = bound + p_.correspondence_margin_m;
    r.bound_m = ip.max_correspondence_m;
    IcpResult res;
    int iterations = 0;
    bool failed = false;
    Pose guess = predicted;
    // Coarse stage: the scan re-sampled at coarse_cell_m against the coarse map, with a
    // correspondence bound halved from the wide one down to the fine one (annealing: the
    // wide bound captures the large rotations of a rolling kayak, the halving stops
    // wrong far matches from biasing the end result).
    const bool coarse = coarse_target_ && scan.coarse.size() >= 50;
    if (coarse && p_.attitude_search_deg > 0)
      guess = attitudeSearch(*coarse_target_, scan.coarse, predictions(scan.t),
                             p_.attitude_search_deg, p_.attitude_search_yaw_deg,
                             p_.attitude_search_step_deg,
                             p_.attitude_search_radius_m);
    if (coarse) {
      double r0 = ip.max_correspondence_m;
      if (p_.coarse_correspondence_m > 0) r0 = std::max(r0, p_.coarse_correspondence_m);
      const double r_end = std::max(p_.fine_correspondence_m, 2.0 * p_.coarse_map_cell_m);
      for (double rb = r0;; rb *= 0.5) {
        IcpParams cp = ip;
        cp.max_correspondence_m = std::max(rb, r_end);
        cp.max_iterations = p_.coarse_iterations;
        cp.metric = p_.coarse_metric;
        // Huber keeps the far matches' pull (a redescending Cauchy would drop them and
        // shrink the basin); the scale follows the bound.
        cp.kernel = RobustKernel::Huber;
        cp.point_fallback = true;
        if (have_velocity && p_.coarse_prior_sigma_m > 0) {
          cp.prior_sigma_m = p_.coarse_prior_sigma_m;
          cp.prior_translation = predicted.translation();
        }
        cp.kernel_scale_m = std::max(ip.kernel_scale_m, 0.25 * cp.max_correspondence_m);
        res = icp(*coarse_target_, scan.coarse, guess, cp);
        iterations += res.iterations;
        if (!res.converged && res.iterations < cp.max_iterations) break;  // lost: keep guess
        guess = res.transform;
        if (rb <= r_end) break;
      }
    }
    {
      IcpParams fine = ip;
      if (p_.fine_correspondence_m > 0)
        fine.max_correspondence_m = std::min(p_.fine_correspondence_m, ip.max_correspondence_m);
      res = icp(target_, scan.sampled, guess, fine);
      iterations += res.iterations;
      failed = !res.converged && res.iterations < fine.max_iterations;
      // Along-track hypotheses: the direction of travel is the one a structure of
      // transverse beams and pillar rows constrains least and the motion model predicts
      // worst (surge in waves), and the fine stage's basin there is only ~0.2 m wide.
      // Only when the motion model's own bound (`bound`: max_accel * gap^2 with a
      // velocity) lets the start be half that distance off: at 10 Hz it is 1.5 cm.
      Eigen::Vector3d along = predicted.translation() - trajectory_.back().pose.translation();
      if (!failed && have_velocity && p_.fine_hypothesis_m > 0 &&
          bound >= 0.5 * p_.fine_hypothesis_m && along.norm() > 1e-3) {
        along.normalize();
        // Screened on every 8th scan point with at most 15 iterations (measured on the
        // jetty: as accurate as whole-scan hypotheses at a fifth of their cost); only a
        // hypothesis that ends clearly better there (2 % more inliers) is refined with the
        // whole scan, and must then beat the first result by 1 % of the scan (ties keep it).
        constexpr std::size_t kStride = 8;
        IcpParams screen_p = fine;
        screen_p.max_iterations = std::min(fine.max_iterations, 15);
        PointCloud thin;
        for (std::size_t k = 0; k < scan.sampled.size(); k += kStride)
          thin.points.push_back(scan.sampled.points[k]);
        const IcpResult here = icp(target_, thin, res.transform, fine);
        for (const double sign : {-1.0, 1.0}) {
          Pose start = res.transform;
          start.translation() += sign * p_.fine_hypothesis_m * along;
          const IcpResult screen = icp(target_, thin, start, screen_p);
          iterations += screen.iterations;
          if (!(screen.overlap > here.overlap + 0.02)) continue;
          const IcpResult alt = icp(target_, scan.sampled, screen.transform, fine);
          iterations += alt.iterations;
          const bool alt_failed = !alt.converged && alt.iterations < fine.max_iterations;
          if (!alt_failed && alt.overlap > res.overlap + 0.01) res = alt;
        }
      }
    }
    r.registered = true;
    r.iterations = iterations;
    r.converged = res.converged;
    r.goodness = res.goodness;
    r.residual_m = res.residual_rmse_m;
    r.overlap = res.overlap;
    r.degeneracy = res.degeneracy;
    r.correspondences = res.correspondences;
    const Pose correction = predicted.inverse() * res.transform;
    r.correction_m = correction.translation().norm();
    r.correction_deg = rotationAngleDeg(correction.linear());
    if (failed || res.correspondences < 10) {
      r.status = ScanStatus::NotConverged;
    } else if (res.goodness < p_.min_goodness) {
      r.status = ScanStatus::LowGoodness;
    } else if (r.correction_m > p_.max_jump_m || r.correction_deg > p_.max_rotation_deg) {
      r.status = ScanStatus::ImplausibleJump;
    } else if (p_.max_residual_ratio > 0 && used_residuals_m_.size() >= kResidualWindow &&
               residual_rejections_ < kMaxResidualRejections) {
      // Median residual of the last used scans: the scene's and the sampling's own level.
      std::vector<double> last(used_residuals_m_.end() - kResidualWindow, used_residuals_m_.end());
      std::nth_element(last.begin(), last.begin() + kResidualWindow / 2, last.end());
      if (res.residual_rmse_m > p_.max_residual_ratio * last[kResidualWindow / 2]) {
        r.status = ScanStatus::HighResidual;
        ++residual_rejections_;
      }
    }
    if (r.status != ScanStatus::Used) {
      r.wall_ms = msSince(t0);
      return r;
    }
    pose = res.transform;
    used_residuals_m_.push_back(res.residual_rmse_m);
    residual_rejections_ = 0;
  } else {
    r.converged = true;  // the first used scan defines the map frame
    r.goodness = 1.0;
  }
  // Algorithm 1 lines 6-7: MergedData = MergedData U T P'.
  target_.insert(scan.sampled, pose);
  target_.removeFarFrom(pose.translation(), p_.map_radius_m);
  if (p_.coarse_cell_m > 0) {
    coarse_map_.insert(scan.sampled, pose);
    coarse_map_.removeFarFrom(pose.translation(), p_.map_radius_m);
    coarse_target_ = std::make_unique<IcpCloudTarget>(coarse_map_.pointCloud(), p_.icp.normal_neighbours,
                                                      p_.coarse_metric == IcpMetric::PointToPlane);
  }
  merged_.add(scan.sampled, pose);
  trajectory_.push_back({scan.t, pose});
  used_.push_back(scan.index);
  r.wall_ms = msSince(t0);
  return r;
}

}  // namespace wl
