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

}  // namespace

AttitudeSearchResult attitudeSearch(const IcpCloudTarget& target, const PointCloud& scan,
                                    const std::vector<Pose>& bases, const AttitudeSearchParams& p) {
  AttitudeSearchResult out;
  if (bases.empty()) return out;
  out.pose = bases.front();
  if (scan.empty() || target.empty() || !(p.roll_pitch_deg > 0)) return out;
  const float r = static_cast<float>(p.radius_m);
  std::vector<Eigen::Vector3f> pts;
  const std::size_t stride =
      std::max<std::size_t>(1, scan.size() / std::max<std::size_t>(p.score_points, 1));
  for (std::size_t i = 0; i < scan.size(); i += stride) pts.push_back(scan.points[i]);

  // Truncated squared distance sum, abandoned once above `bound`.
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
  std::atomic<double> bound{std::numeric_limits<double>::infinity()};
  std::vector<double> scores;
  auto bestOf = [&](const std::vector<Candidate>& cand) {
    scores.assign(cand.size(), 0.0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cand.size(), 8),
                      [&](const tbb::blocked_range<std::size_t>& rg) {
                        for (std::size_t c = rg.begin(); c != rg.end(); ++c) {
                          scores[c] = score(cand[c].pose, bound.load(std::memory_order_relaxed));
                          double cur = bound.load(std::memory_order_relaxed);
                          while (scores[c] < cur && !bound.compare_exchange_weak(cur, scores[c])) {
                          }
                        }
                      });
    return static_cast<std::size_t>(std::min_element(scores.begin(), scores.end()) -
                                    scores.begin());
  };

  // Level 1: the whole range from every base.
  const double step = std::max(p.step_deg, 0.5);
  const int n = std::max(1, static_cast<int>(std::round(p.roll_pitch_deg / step)));
  const int ny = std::max(0, static_cast<int>(std::round(p.yaw_deg / step)));
  std::vector<Candidate> cand;
  cand.reserve(bases.size() * (2 * n + 1) * (2 * n + 1) * (2 * ny + 1));
  for (std::size_t b = 0; b < bases.size(); ++b)
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j)
        for (int k = -ny; k <= ny; ++k) {
          const Eigen::Vector3d off = Eigen::Vector3d(i, j, k) * step;
          cand.push_back({rotated(bases[b], off), b, off});
        }
  out.candidates = static_cast<int>(cand.size());
  std::size_t bi = bestOf(cand);
  Candidate best = cand[bi];
  // Levels 2 and 3: the best and its 26 neighbours at half and a quarter of the step.
  for (double h : {0.5 * step, 0.25 * step}) {
    cand.clear();
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const Eigen::Vector3d d = Eigen::Vector3d(i, j, k) * h;
          cand.push_back({rotated(best.pose, d), best.base, best.offset_deg + d});
        }
    out.candidates += static_cast<int>(cand.size());
    bi = bestOf(cand);
    best = cand[bi];
  }
  out.pose = best.pose;
  out.base = best.base;
  out.offset_deg = best.offset_deg;
  out.score = scores[bi];
  const double edge_rp = n * step - 0.5 * step, edge_yaw = ny * step - 0.5 * step;
  out.at_edge = std::abs(best.offset_deg.x()) >= edge_rp ||
                std::abs(best.offset_deg.y()) >= edge_rp ||
                (ny > 0 && std::abs(best.offset_deg.z()) >= edge_yaw);
  return out;
}

}  // namespace wl
