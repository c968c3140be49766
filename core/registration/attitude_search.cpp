#include "core/registration/attitude_search.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "core/registration/icp.hpp"

namespace wl {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Candidate {
  Pose pose;
  std::size_t base = 0;
  Eigen::Vector3d offset_deg;
};

Pose rotated(const Pose& base, const Eigen::Vector3d& offset_deg) {
  Pose c = base;
  c.linear() = base.linear() * (Eigen::AngleAxisd(offset_deg.x() * kDeg, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(offset_deg.y() * kDeg, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(offset_deg.z() * kDeg, Eigen::Vector3d::UnitZ()))
                                   .toRotationMatrix();
  return c;
}

// Scores candidate attitudes: the truncated squared distance of ~score_points scan
// points to the coarse map, each candidate abandoned once above the best score reached
// so far (shared by the threads; a candidate is dropped only when strictly above a score
// another reached, so the best does not depend on thread timing).
class AttitudeScorer {
 public:
  AttitudeScorer(const IcpCloudTarget& target, const PointCloud& scan,
                 const AttitudeSearchParams& p)
      : target_(target), r_(static_cast<float>(p.radius_m)) {
    const std::size_t stride =
        std::max<std::size_t>(1, scan.size() / std::max<std::size_t>(p.score_points, 1));
    for (std::size_t i = 0; i < scan.size(); i += stride) pts_.push_back(scan.points[i]);
  }

  // Index of the best candidate; its score is score(index).
  std::size_t best(const std::vector<Candidate>& cand) {
    scores_.assign(cand.size(), 0.0);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, cand.size(), 8),
        [&](const tbb::blocked_range<std::size_t>& rg) {
          for (std::size_t c = rg.begin(); c != rg.end(); ++c) {
            scores_[c] = score(cand[c].pose, bound_.load(std::memory_order_relaxed));
            double cur = bound_.load(std::memory_order_relaxed);
            while (scores_[c] < cur && !bound_.compare_exchange_weak(cur, scores_[c])) {
            }
          }
        });
    return static_cast<std::size_t>(std::min_element(scores_.begin(), scores_.end()) -
                                    scores_.begin());
  }
  double score(std::size_t index) const { return scores_[index]; }

 private:
  // Truncated squared distance sum, abandoned once above `bound`.
  double score(const Pose& T, double bound) const {
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    double acc = 0;
    for (const Eigen::Vector3f& pt : pts_) {
      const Eigen::Vector3f q = R * pt + t;
      Eigen::Vector3f m;
      std::uint32_t id = 0;
      acc += target_.nearest(q, r_, &m, &id) ? static_cast<double>((m - q).squaredNorm())
                                             : static_cast<double>(r_) * r_;
      if (acc > bound) break;
    }
    return acc;
  }

  const IcpCloudTarget& target_;
  const float r_;
  std::vector<Eigen::Vector3f> pts_;
  std::atomic<double> bound_{std::numeric_limits<double>::infinity()};
  std::vector<double> scores_;
};

// Level 1: roll, pitch (+-n steps) and yaw (+-ny steps) offsets from every base.
std::vector<Candidate> gridCandidates(const std::vector<Pose>& bases, int n, int ny, double step) {
  std::vector<Candidate> cand;
  cand.reserve(bases.size() * (2 * n + 1) * (2 * n + 1) * (2 * ny + 1));
  for (std::size_t b = 0; b < bases.size(); ++b)
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j)
        for (int k = -ny; k <= ny; ++k) {
          const Eigen::Vector3d off = Eigen::Vector3d(i, j, k) * step;
          cand.push_back({rotated(bases[b], off), b, off});
        }
  return cand;
}

// Levels 2 and 3: a candidate and its 26 neighbours at offsets of h.
std::vector<Candidate> neighbourCandidates(const Candidate& best, double h) {
  std::vector<Candidate> cand;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const Eigen::Vector3d d = Eigen::Vector3d(i, j, k) * h;
        cand.push_back({rotated(best.pose, d), best.base, best.offset_deg + d});
      }
  return cand;
}

}  // namespace

AttitudeSearchResult attitudeSearch(const IcpCloudTarget& target, const PointCloud& scan,
                                    const std::vector<Pose>& bases, const AttitudeSearchParams& p) {
  AttitudeSearchResult out;
  if (bases.empty()) return out;
  out.pose = bases.front();
  if (scan.empty() || target.empty() || !(p.roll_pitch_deg > 0)) return out;
  AttitudeScorer scorer(target, scan, p);
  const double step = std::max(p.step_deg, 0.5);
  const int n = std::max(1, static_cast<int>(std::round(p.roll_pitch_deg / step)));
  const int ny = std::max(0, static_cast<int>(std::round(p.yaw_deg / step)));
  std::vector<Candidate> cand = gridCandidates(bases, n, ny, step);
  out.candidates = static_cast<int>(cand.size());
  std::size_t bi = scorer.best(cand);
  Candidate best = cand[bi];
  for (double h : {0.5 * step, 0.25 * step}) {
    cand = neighbourCandidates(best, h);
    out.candidates += static_cast<int>(cand.size());
    bi = scorer.best(cand);
    best = cand[bi];
  }
  out.pose = best.pose;
  out.base = best.base;
  out.offset_deg = best.offset_deg;
  out.score = scorer.score(bi);
  const double edge_rp = n * step - 0.5 * step, edge_yaw = ny * step - 0.5 * step;
  out.at_edge = std::abs(best.offset_deg.x()) >= edge_rp ||
                std::abs(best.offset_deg.y()) >= edge_rp ||
                (ny > 0 && std::abs(best.offset_deg.z()) >= edge_yaw);
  return out;
}

}  // namespace wl
