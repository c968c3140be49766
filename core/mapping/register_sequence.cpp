#include "core/mapping/register_sequence.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "core/common/stopwatch.hpp"
#include "core/mapping/scan_cache.hpp"
#include "core/registration/global_alignment.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_grid.hpp"

namespace wl {

double scanPeriod(const ScanSequence& seq) {
  std::vector<double> d;
  for (std::size_t i = 1; i < seq.size(); ++i) d.push_back(seq.timestamp(i) - seq.timestamp(i - 1));
  if (d.empty()) return 0.1;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2] > 0 ? d[d.size() / 2] : 0.1;
}

std::size_t SequenceRegistration::rejected() const {
  return static_cast<std::size_t>(std::count_if(
      scans.begin(), scans.end(), [](const ScanRecord& r) { return !hasPose(r.status); }));
}

namespace {

class Tracker {
 public:
  Tracker(const ScanSequence& seq, const RegistrationParams& p, Progress& progress)
      : seq_(seq),
        p_(p),
        progress_(progress),
        cache_(seq, p),
        period_(scanPeriod(seq)),
        tol_(0.3 * period_),
        main_(std::make_unique<OnlineRegistration>(p)) {
    step_s_ = p_.dt_s > 0 ? p_.dt_s : period_;
    grid_t_ = seq.empty() ? 0.0 : seq.timestamp(0);
  }

  SequenceRegistration run();

 private:
  OnlineRegistration& reg() { return segment_ ? *segment_ : *main_; }
  double ts(std::size_t i) const { return seq_.timestamp(i); }
  bool bootstrapping(double t) const;
  bool isMapTime(double t) const { return p_.dt_s <= 0 || t >= grid_t_ - tol_ || bootstrapping(t); }
  std::size_t chooseCandidate(std::size_t from);
  std::size_t guessNext(std::size_t c) const;
  void advanceGrid(double t_used);
  void finish(std::size_t i, ScanRecord rec);
  std::size_t recover(std::size_t i);
  ScanRecord relocalise(const PreparedScan& scan, ScanRole role);
  void startSegment(std::size_t i, const PreparedScan& scan);
  void tryJoin(double t);
  // A segment still open is abandoned: its scans become unjoined_segment.
  void abandonSegment();
  // The steps of run(): the scan that defines the map frame; one registration of
  // Algorithm 1 from scan i on (the first scan after the one it finished, or nullopt past
  // the end); the bookkeeping of a kept scan; the result.
  std::size_t defineFrame(std::size_t i);
  std::optional<std::size_t> registerNext(std::size_t i);
  void onKept(std::size_t c, const ScanRecord& rec, ScanRole role);
  SequenceRegistration collect(std::chrono::steady_clock::time_point t_start);

  const ScanSequence& seq_;
  const RegistrationParams& p_;
  Progress& progress_;
  ScanCache cache_;
  const double period_, tol_;
  std::unique_ptr<OnlineRegistration> main_, segment_;
  std::map<std::size_t, ScanRecord> records_;
  std::map<std::size_t, int> attempts_;
  RecoveryCounts recovery_;
  double grid_t_ = 0, step_s_ = 1.0;
  static constexpr int kMaxDemotions = 5;
  int demotions_ = 0;        // consecutive doubtful map scans kept as tracking scans
  int failures_ = 0;         // consecutive failed scans at the sensor's rate
  double lost_since_t_ = 0;  // time of the first of them
  double last_relocalise_t_ = -1e300;
  double last_join_t_ = -1e300;
  int segment_id_ = 0;
};

bool Tracker::bootstrapping(double t) const {
  const Trajectory& tr = main_->trajectory();
  return !tr.empty() && p_.tracking.bootstrap_s > 0 &&
         t - tr.front().t < p_.tracking.bootstrap_s - tol_;
}

void Tracker::advanceGrid(double t_used) {
  // Every scan while bootstrapping (no velocity yet: the first step's bound of
  // max_speed * dt reaches a jetty's pillar period and can alias), then every dt on the
  // grid of the first used scan (multiples of dt after it).
  if (p_.dt_s <= 0 || bootstrapping(t_used)) {
    grid_t_ = t_used;
    return;
  }
  const double t0 = main_->trajectory().empty() ? grid_t_ : main_->trajectory().front().t;
  grid_t_ = t0 + p_.dt_s * (std::floor((t_used + tol_ - t0) / p_.dt_s) + 1.0);
}

std::size_t Tracker::chooseCandidate(std::size_t from) {
  OnlineRegistration& r = reg();
  const double t_last = r.trajectory().back().t;
  double target = grid_t_;
  if (p_.tracking.adaptive && p_.dt_s > 0 && !bootstrapping(grid_t_)) {
    double want = t_last + step_s_;
    // The turn the motion model expects until the grid scan must stay within the attitude
    // search's yaw budget (a turn rate that changes, as at a structure's end, leaves both
    // the kept and the extrapolated heading behind).
    const double budget_deg =
        p_.tracking.rotation_budget_share * std::max(p_.attitude.yaw_deg, 1.0);
    const MotionPrediction pred = r.predict(grid_t_);
    const double rate = pred.yaw_rate_deg_s;
    if (rate * (grid_t_ - t_last) > budget_deg)
      want = std::min(want, t_last + std::max(period_, budget_deg / rate));
    // The translation the motion model cannot predict (max_accel * gap^2) must stay within
    // the coarse stage's reach: at the defaults (1.5 m/s^2, 4 m) a gap up to 1.6 s, so
    // only a longer dt takes tracking scans for this.
    const double accel = p_.prediction.max_accel_mps2, reach = p_.coarse.correspondence_m;
    if (pred.have_velocity && accel > 0 && reach > 0 &&
        accel * std::pow(grid_t_ - t_last, 2) > reach)
      want = std::min(want, t_last + std::max(period_, std::sqrt(reach / accel)));
    target = std::min(target, want);
  }
  std::size_t j = from;
  while (j < seq_.size() && ts(j) < target - tol_) ++j;
  return j;
}

std::size_t Tracker::guessNext(std::size_t c) const {
  // The scan taken next if c is kept: the next grid time, or sooner at the tracking step.
  const double t_c = ts(c);
  double next = t_c + period_;
  if (p_.dt_s > 0 && !bootstrapping(t_c)) {
    const double t0 = main_->trajectory().empty() ? t_c : main_->trajectory().front().t;
    const double grid = t0 + p_.dt_s * (std::floor((t_c + tol_ - t0) / p_.dt_s) + 1.0);
    next = std::min(grid, t_c + std::min(p_.dt_s, 2.0 * step_s_));
  }
  std::size_t j = c + 1;
  while (j < seq_.size() && ts(j) < next - tol_) ++j;
  return j;
}

void Tracker::finish(std::size_t i, ScanRecord rec) {
  if (auto it = attempts_.find(i); it != attempts_.end()) rec.attempts += it->second;
  if (segment_) rec.segment = segment_id_;
  records_[i] = rec;
}

ScanRecord Tracker::relocalise(const PreparedScan& scan, ScanRole role) {
  OnlineRegistration& r = reg();
  const StampedPose& last = r.trajectory().back();
  const RecoveryParams& rp = p_.recovery;
  // The map around the last pose, and the region the vehicle can have reached since.
  const PointCloud all = r.coarseMap().pointCloud();
  PointCloud near;
  const Eigen::Vector3f c = last.pose.translation().cast<float>();
  const float r2 = static_cast<float>(rp.search_radius_m * rp.search_radius_m);
  for (const auto& q : all.points)
    if ((q - c).squaredNorm() <= r2) near.points.push_back(q);
  GlobalAlignmentParams gp;
  gp.feature_cell_m = rp.feature_cell_m;
  gp.normal_radius_m = rp.normal_radius_m;
  gp.feature_radius_m = rp.feature_radius_m;
  gp.seed = static_cast<std::uint32_t>(scan.index + 1);
  const double reach =
      p_.prediction.max_speed_mps * (scan.t - last.t) + p_.prediction.correspondence_margin_m;
  // Turn and roll since then: the kayak's turn rate (35 deg/s) plus the waves' roll.
  constexpr double kMaxTurnDegPerS = 45.0, kMaxWaveDeg = 30.0;
  const double turn = std::min(180.0, kMaxTurnDegPerS * (scan.t - last.t) + kMaxWaveDeg);
  const GlobalAlignmentResult ga =
      alignGlobally(scan.sampled, near, last.pose.translation(), gp,
                    PlausibleRegion{last.pose.translation(), reach, last.pose.linear(), turn});
  ++recovery_.relocalisation_attempts;
  if (!ga.found) {
    ScanRecord rec = recordFor(scan);
    rec.status = ScanStatus::NotConverged;
    rec.relocalised = true;
    return rec;
  }
  return r.addFrom(scan, ga.transform, role);
}

void Tracker::abandonSegment() {
  if (!segment_) return;
  for (auto& [k, rec] : records_)
    if (rec.segment == segment_id_ && hasPose(rec.status)) rec.status = ScanStatus::UnjoinedSegment;
  segment_.reset();
}

void Tracker::startSegment(std::size_t i, const PreparedScan& scan) {
  abandonSegment();
  segment_ = std::make_unique<OnlineRegistration>(p_);
  ++segment_id_;
  ++recovery_.segments_started;
  ScanRecord rec = segment_->add(scan, ScanRole::Map);
  finish(i, rec);
  failures_ = 0;
  step_s_ = period_;
  last_join_t_ = scan.t;
}

void Tracker::tryJoin(double t) {
  if (!segment_ || t - last_join_t_ < p_.recovery.rejoin_every_s - tol_) return;
  last_join_t_ = t;
  // Enough of the structure seen in the segment to recognise it.
  constexpr std::size_t kMinSegmentPoses = 3;
  if (segment_->trajectory().size() < kMinSegmentPoses) return;
  const StampedPose& main_last = main_->trajectory().back();
  const RecoveryParams& rp = p_.recovery;
  const PointCloud seg_map = segment_->coarseMap().pointCloud();
  const PointCloud main_map = main_->coarseMap().pointCloud();
  GlobalAlignmentParams gp;
  gp.feature_cell_m = rp.feature_cell_m;
  gp.normal_radius_m = rp.normal_radius_m;
  gp.feature_radius_m = rp.feature_radius_m;
  gp.seed = static_cast<std::uint32_t>(segment_id_ * 1000 + 17);
  // The segment's frame is its first scan's: it lies where the vehicle can have gone since
  // the main map's last pose.
  const double t_seg0 = segment_->trajectory().front().t;
  const double reach =
      p_.prediction.max_speed_mps * (t_seg0 - main_last.t) + p_.prediction.correspondence_margin_m;
  ++recovery_.relocalisation_attempts;
  const GlobalAlignmentResult ga = alignGlobally(
      seg_map, main_map, main_last.pose.translation(), gp,
      PlausibleRegion{main_last.pose.translation(), reach, main_last.pose.linear(), 180.0});
  if (!ga.found) return;
  // Refined by the fine stage's ICP, map against map, and joined only on a fit as good as
  // the main map's recent registrations both ways: most of the segment's map on the main
  // map, and most of the main map where the segment's lies on the segment's (a different
  // structure with a similar deck explains the first, not the second: the main map's
  // pillars or walls there have no counterpart).
  IcpParams ip = p_.fine.icp;
  ip.max_correspondence_m = std::max(p_.fine.correspondence_m, 2.0 * p_.cell_size_m);
  const PointCloud seg_points = voxelDownsample(segment_->target().pointCloud(), p_.cell_size_m);
  const IcpResult res = icp(main_->target(), seg_points, ga.transform, ip);
  const double recent = main_->policy().recentOverlap();
  constexpr double kJoinOverlapShare = 0.7;
  if (!res.converged || res.goodness < p_.rejection.min_goodness ||
      res.overlap < kJoinOverlapShare * recent)
    return;
  // The reverse: main map points inside the segment map's bounding box (main frame).
  Eigen::AlignedBox3f box;
  for (const auto& q : seg_points.points)
    box.extend((res.transform * q.cast<double>()).cast<float>());
  PointCloud main_inside;
  const PointCloud main_points = voxelDownsample(main_->target().pointCloud(), p_.cell_size_m);
  for (const auto& q : main_points.points)
    if (box.contains(q)) main_inside.points.push_back(q);
  IcpParams eval = ip;
  eval.max_iterations = 0;
  const IcpResult back = icp(segment_->target(), main_inside, res.transform.inverse(), eval);
  constexpr double kJoinReverseShare = 0.5;  // the main map also holds what the segment never saw
  if (main_inside.size() >= 50 && back.overlap < kJoinReverseShare * recent) return;
  main_->absorb(*segment_, res.transform);
  segment_.reset();
  ++recovery_.segments_joined;
}

std::size_t Tracker::recover(std::size_t i) {
  const PreparedScan& scan = cache_.get(i);
  const double t = scan.t;
  const ScanRole role = isMapTime(t) ? ScanRole::Map : ScanRole::Track;
  if (scan.points_used < p_.scan.min_points_per_scan || scan.sampled.empty()) {
    ScanRecord rec;
    rec.index = i;
    rec.t = t;
    rec.points_raw = scan.points_raw;
    rec.points_used = scan.points_used;
    rec.status = ScanStatus::TooFewPoints;
    finish(i, rec);
    return i + 1;
  }
  if (t - last_relocalise_t_ >= p_.recovery.relocalise_every_s - tol_) {
    last_relocalise_t_ = t;
    ScanRecord rec = relocalise(scan, role);
    finish(i, rec);
    if (hasPose(rec.status)) {
      ++recovery_.relocalisations;
      failures_ = 0;
      step_s_ = period_;
      if (role == ScanRole::Map) advanceGrid(t);
      return i + 1;
    }
  }
  if (t - lost_since_t_ >= p_.recovery.segment_after_s - tol_) startSegment(i, scan);
  return i + 1;
}

std::size_t Tracker::defineFrame(std::size_t i) {
  ScanRecord rec = reg().add(cache_.get(i), ScanRole::Map);
  const bool kept = hasPose(rec.status);
  finish(i, rec);
  if (kept) advanceGrid(ts(i));
  return i + 1;
}

void Tracker::onKept(std::size_t c, const ScanRecord& rec, ScanRole role) {
  const double t_c = ts(c);
  finish(c, rec);
  failures_ = 0;
  if (role == ScanRole::Map && rec.status == ScanStatus::Used) {
    advanceGrid(t_c);
    demotions_ = 0;
  } else if (role == ScanRole::Map) {
    ++demotions_;
  }
  step_s_ = std::min(p_.dt_s > 0 ? p_.dt_s : period_, 2.0 * step_s_);
  if (segment_) tryJoin(t_c);
}

std::optional<std::size_t> Tracker::registerNext(std::size_t i) {
  const std::size_t n = seq_.size();
  std::size_t c = failures_ > 0 ? i : chooseCandidate(i);
  const double t_last = reg().trajectory().back().t;
  // Past the last grid time: the last scan, so that the trajectory reaches the end of
  // the mission (as a tracking scan).
  if (c >= n && i < n && ts(n - 1) > t_last + period_ + tol_) c = n - 1;
  if (c >= n) return std::nullopt;
  const double t_c = ts(c);
  const bool long_gap = t_c - t_last > period_ + tol_;
  const bool may_shorten = p_.tracking.adaptive && long_gap && failures_ == 0;
  const ScanRole role = isMapTime(t_c) ? ScanRole::Map : ScanRole::Track;
  const PreparedScan& scan = cache_.get(c);
  cache_.prefetch(guessNext(c));
  // A doubtful map scan that cannot be retried from closer is kept for its pose only, at
  // most kMaxDemotions times in a row (then the view has changed for good and the map
  // must follow it).
  const bool demote = role == ScanRole::Map && demotions_ < kMaxDemotions && !bootstrapping(t_c);
  ScanRecord rec = reg().add(scan, role, /*keep_doubtful=*/!may_shorten, demote);
  if (hasPose(rec.status)) {
    onKept(c, rec, role);
    return c + 1;
  }
  if (rec.status == ScanStatus::TooFewPoints) {  // a sky-looking scan: the next one
    finish(c, rec);
    return c + 1;
  }
  if (may_shorten) {
    // Failed or doubtful over a long gap: register a scan in between first.
    const double half = 0.5 * (t_c - t_last);
    step_s_ = std::max(period_, half);
    if (chooseCandidate(i) < c) {
      ++attempts_[c];
      return i;
    }
  }
  finish(c, rec);
  if (failures_++ == 0) lost_since_t_ = t_c;
  return c + 1;
}

SequenceRegistration Tracker::collect(std::chrono::steady_clock::time_point t_start) {
  abandonSegment();
  SequenceRegistration out;
  out.scans_available = seq_.size();
  out.trajectory = main_->trajectory();
  out.used_indices = main_->usedIndices();
  for (auto& [k, rec] : records_) out.scans.push_back(rec);
  out.map = main_->mergedMap();
  out.recovery = recovery_;
  out.wall_s = secondsSince(t_start);
  return out;
}

SequenceRegistration Tracker::run() {
  const auto t_start = std::chrono::steady_clock::now();
  const std::size_t n = seq_.size();
  const int k_fail = std::max(1, p_.recovery.failures_before_relocalise);
  std::size_t i = 0;  // the first scan after the last one finished
  while (i < n) {
    progress_.update(i, n, "scan " + std::to_string(i));
    if (reg().trajectory().empty()) {
      i = defineFrame(i);
    } else if (failures_ >= k_fail) {
      i = recover(i);
    } else if (const std::optional<std::size_t> next = registerNext(i)) {
      i = *next;
    } else {
      break;
    }
  }
  progress_.update(n, n, "registered");
  return collect(t_start);
}

}  // namespace

SequenceRegistration registerSequence(const ScanSequence& seq, const RegistrationParams& p,
                                      Progress& progress) {
  return Tracker(seq, p, progress).run();
}

}  // namespace wl
