#pragma once
// Exact nearest-neighbour queries for the source points of one ICP call, reusing what the
// previous iterations found (the target does not change within a call; every source
// point is queried once per iteration, by one thread).
//
// Per source point i it keeps the last match m_i and, once known, a candidate list: every
// target point within reach R_i of the query c_i where the list was filled. For a new
// query q with bound r:
//  - the nearest target point within r lies within need = min(r, |q - m_i|) of q (m_i is
//    a target point), so a search of radius `need` finds it;
//  - every target point within `need` of q lies within need + |q - c_i| of c_i, so when
//    need + |q - c_i| <= R_i the list holds it and a scan of the list (bound r) returns
//    the same point as a search of the whole target.
// Otherwise the list is refilled around q with R = need + margin (Target::within), or,
// when that overflows the list's capacity (and on the first query), the target's own
// nearest() runs with radius `need`. The answer is the target's nearest point within r
// in every case (up to exact distance ties); only the work changes: near convergence
// ICP moves points by micrometres and each query scans a few list entries.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace wl {

class NearestCache {
 public:
  static constexpr int kCapacity = 12;
  explicit NearestCache(std::size_t n)
      : match_(n),
        state_(n, kNever),
        centre_(n),
        reach_(n, 0.f),
        count_(n, 0),
        pts_(n * kCapacity),
        ids_(n * kCapacity) {}

  // Target: nearest(q, r, &pt, &id) and within(q, r, pts, ids, capacity) as IcpCloudTarget.
  template <class Target>
  bool nearest(const Target& target, std::size_t i, const Eigen::Vector3f& q, float bound,
               Eigen::Vector3f* pt, std::uint32_t* id) {
    float need = bound;
    if (state_[i] == kMatched) {
      const float d = (match_[i] - q).norm();
      if (d <= bound) need = d;
    }
    // Rounding allowance of the distance tests (relative float error ~1e-7).
    const float need_safe = std::min(bound, need * (1.f + 1e-4f) + 1e-6f);
    bool found = false;
    const bool list_valid =
        reach_[i] > 0 && (need + (q - centre_[i]).norm()) * (1.f + 1e-4f) + 1e-6f <= reach_[i];
    if (list_valid) {
      found = scan(i, q, bound, pt, id);
    } else if (state_[i] == kNever) {
      found = target.nearest(q, bound, pt, id);
    } else {
      const float reach = need_safe + margin(need_safe);
      const std::size_t o = i * kCapacity;
      const int n = target.within(q, reach, &pts_[o], &ids_[o], kCapacity);
      if (n <= kCapacity) {
        reach_[i] = reach;
        centre_[i] = q;
        count_[i] = static_cast<std::uint8_t>(n);
        found = scan(i, q, bound, pt, id);
      } else {
        reach_[i] = 0;
        found = target.nearest(q, need_safe, pt, id);
      }
    }
    state_[i] = found ? kMatched : kMissed;
    if (found) match_[i] = *pt;
    return found;
  }

 private:
  enum : std::uint8_t { kNever, kMissed, kMatched };
  // How far the query may move before the list is refilled: a list over a wider ball
  // lives longer but costs more to fill and scan.
  static float margin(float need) { return std::max(0.05f, 0.5f * need); }
  bool scan(std::size_t i, const Eigen::Vector3f& q, float bound, Eigen::Vector3f* pt,
            std::uint32_t* id) const {
    const std::size_t o = i * kCapacity;
    float best = bound * bound;
    int k_best = -1;
    for (int k = 0; k < count_[i]; ++k) {
      const float d2 = (pts_[o + k] - q).squaredNorm();
      if (d2 <= best) {  // the last of equal distances, as the targets' own searches
        best = d2;
        k_best = k;
      }
    }
    if (k_best < 0) return false;
    *pt = pts_[o + k_best];
    *id = ids_[o + k_best];
    return true;
  }

  std::vector<Eigen::Vector3f> match_;
  std::vector<std::uint8_t> state_;
  std::vector<Eigen::Vector3f> centre_;
  std::vector<float> reach_;  // 0: no list
  std::vector<std::uint8_t> count_;
  std::vector<Eigen::Vector3f> pts_;
  std::vector<std::uint32_t> ids_;
};

}  // namespace wl
