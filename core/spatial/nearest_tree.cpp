#include "core/spatial/nearest_tree.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace wl {
namespace {

constexpr std::uint32_t kLeafSize = 8;
constexpr std::uint32_t kLeaf = 3;  // Node::dim of a leaf

}  // namespace

// Nodes in pre-order (the left child of node i is i + 1). An inner node splits its points
// at the median along the axis of largest extent; low / high are the largest coordinate
// on the left and the smallest on the right along that axis (the gap is empty space), so
// the search bounds the distance to the far side with (q - high)^2 or (low - q)^2 and
// accumulates it per axis (Arya & Mount's incremental distance, as nanoflann does).
struct NearestTree3f::Node {
  float low = 0, high = 0;
  std::uint32_t right = 0;           // inner: index of the right child
  std::uint32_t begin = 0, end = 0;  // leaf: range in pts_
  std::uint32_t dim = kLeaf;
};

NearestTree3f::NearestTree3f(const std::vector<Eigen::Vector3f>& points) {
  checkPointIndexSize(points.size(), "NearestTree3f");
  const auto n = static_cast<std::uint32_t>(points.size());
  if (n == 0) return;
  std::vector<std::uint32_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0u);
  nodes_.reserve(2 * (n / kLeafSize + 1));
  build(points, perm, 0, n);
  pts_.resize(n);
  index_ = std::move(perm);
  for (std::uint32_t i = 0; i < n; ++i) pts_[i] = points[index_[i]];
  root_lo_ = root_hi_ = pts_[0];
  for (const Eigen::Vector3f& p : pts_) {
    root_lo_ = root_lo_.cwiseMin(p);
    root_hi_ = root_hi_.cwiseMax(p);
  }
}

NearestTree3f::~NearestTree3f() = default;

std::uint32_t NearestTree3f::build(const std::vector<Eigen::Vector3f>& points,
                                   std::vector<std::uint32_t>& perm, std::uint32_t b,
                                   std::uint32_t e) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3f lo = points[perm[b]], hi = lo;
  for (std::uint32_t i = b + 1; i < e; ++i) {
    lo = lo.cwiseMin(points[perm[i]]);
    hi = hi.cwiseMax(points[perm[i]]);
  }
  Eigen::Vector3f::Index dim = 0;
  const float extent = (hi - lo).maxCoeff(&dim);
  if (e - b <= kLeafSize || !(extent > 0)) {  // small, or all points equal
    nodes_[id].begin = b;
    nodes_[id].end = e;
    return id;
  }
  const std::uint32_t m = b + (e - b) / 2;
  const int d = static_cast<int>(dim);
  std::nth_element(perm.begin() + b, perm.begin() + m, perm.begin() + e,
                   [&](std::uint32_t x, std::uint32_t y) { return points[x][d] < points[y][d]; });
  float low = -std::numeric_limits<float>::infinity();
  for (std::uint32_t i = b; i < m; ++i) low = std::max(low, points[perm[i]][d]);
  const float high = points[perm[m]][d];  // the smallest of [m, e) after nth_element
  build(points, perm, b, m);
  const std::uint32_t right = build(points, perm, m, e);
  Node& node = nodes_[id];
  node.dim = static_cast<std::uint32_t>(d);
  node.low = low;
  node.high = high;
  node.right = right;
  return id;
}

namespace {

// Squared distance from q to the box [lo, hi], per axis and summed.
float boxDistance(const Eigen::Vector3f& q, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                  float* per_axis) {
  float sum = 0;
  for (int k = 0; k < 3; ++k) {
    float d = 0;
    if (q[k] < lo[k]) d = (q[k] - lo[k]) * (q[k] - lo[k]);
    if (q[k] > hi[k]) d = (q[k] - hi[k]) * (q[k] - hi[k]);
    per_axis[k] = d;
    sum += d;
  }
  return sum;
}

inline float dist2(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return dx * dx + dy * dy + dz * dz;
}

// The child of split node `id` on q's side of the gap (the left child is stored at id + 1)
// first, then the other with the squared distance from q across the gap to it.
struct ChildOrder {
  std::uint32_t near_id, far_id;
  float cut;
};
template <class Node>
inline ChildOrder childOrder(std::uint32_t id, const Node& nd, const Eigen::Vector3f& q) {
  const float v = q[static_cast<int>(nd.dim)];
  const float d_low = v - nd.low, d_high = v - nd.high;
  if (d_low + d_high < 0) return {id + 1, nd.right, d_high * d_high};
  return {nd.right, id + 1, d_low * d_low};
}

}  // namespace

// Depth-first, near side first; the far side only when its lower bound is within the
// current best (inclusive), so the result is the exact nearest point.
struct NearestTree3f::NearestSearch {
  const NearestTree3f& tree;
  Eigen::Vector3f q;
  float best;
  std::uint32_t found = std::numeric_limits<std::uint32_t>::max();
  float axis[3] = {0, 0, 0};
  NearestSearch(const NearestTree3f& t, const Eigen::Vector3f& query, float best_d2)
      : tree(t), q(query), best(best_d2) {}
  void run(std::uint32_t id, float mind) {
    const Node& nd = tree.nodes_[id];
    if (nd.dim == kLeaf) {
      const Eigen::Vector3f* p = tree.pts_.data();
      for (std::uint32_t i = nd.begin; i < nd.end; ++i) {
        const float d = dist2(p[i], q);
        if (d <= best) {
          best = d;
          found = i;
        }
      }
      return;
    }
    const int k = static_cast<int>(nd.dim);
    const auto [near_id, far_id, cut] = childOrder(id, nd, q);
    run(near_id, mind);
    const float saved = axis[k];
    const float far_mind = mind + cut - saved;
    if (far_mind <= best) {
      axis[k] = cut;
      run(far_id, far_mind);
      axis[k] = saved;
    }
  }
};

bool NearestTree3f::nearest(const Eigen::Vector3f& q, float max_distance_m, std::uint32_t* index,
                            float* distance2) const {
  if (nodes_.empty() || !q.allFinite()) return false;
  NearestSearch s(*this, q, max_distance_m * max_distance_m);
  const float mind = boxDistance(q, root_lo_, root_hi_, s.axis);
  if (mind > s.best) return false;
  s.run(0, mind);
  if (s.found == std::numeric_limits<std::uint32_t>::max()) return false;
  *index = index_[s.found];
  *distance2 = s.best;
  return true;
}

struct NearestTree3f::WithinSearch {
  const NearestTree3f& tree;
  Eigen::Vector3f q;
  float r2;
  std::uint32_t* idx;
  int capacity;
  int count = 0;
  float axis[3] = {0, 0, 0};
  WithinSearch(const NearestTree3f& t, const Eigen::Vector3f& query, float radius2,
               std::uint32_t* i, int cap)
      : tree(t), q(query), r2(radius2), idx(i), capacity(cap) {}
  // False once there are more than capacity points (the search stops).
  bool run(std::uint32_t id, float mind) {
    const Node& nd = tree.nodes_[id];
    if (nd.dim == kLeaf) {
      const Eigen::Vector3f* p = tree.pts_.data();
      for (std::uint32_t i = nd.begin; i < nd.end; ++i) {
        if (!(dist2(p[i], q) <= r2)) continue;
        if (count == capacity) {
          ++count;
          return false;
        }
        idx[count++] = tree.index_[i];
      }
      return true;
    }
    const int a = static_cast<int>(nd.dim);
    const auto [near_id, far_id, cut] = childOrder(id, nd, q);
    if (!run(near_id, mind)) return false;
    const float saved = axis[a];
    const float far_mind = mind + cut - saved;
    if (far_mind <= r2) {
      axis[a] = cut;
      const bool go_on = run(far_id, far_mind);
      axis[a] = saved;
      return go_on;
    }
    return true;
  }
};

int NearestTree3f::within(const Eigen::Vector3f& q, float radius_m, std::uint32_t* indices,
                          int capacity) const {
  if (nodes_.empty() || !q.allFinite()) return 0;
  WithinSearch s(*this, q, radius_m * radius_m, indices, capacity);
  const float mind = boxDistance(q, root_lo_, root_hi_, s.axis);
  if (mind > s.r2) return 0;
  s.run(0, mind);
  return s.count;
}

static_assert(PointIndex3f<NearestTree3f>);

}  // namespace wl
