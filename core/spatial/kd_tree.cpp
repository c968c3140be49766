#include "core/spatial/kd_tree.hpp"

#include <cmath>
#include <limits>
#include <nanoflann.hpp>

namespace wl {
namespace {

struct CloudAdaptor {
  const std::vector<Eigen::Vector3f>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return pts[i][static_cast<int>(dim)];
  }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox&) const {
    return false;
  }
};

// nanoflann offers a point to a result set only when its squared distance is strictly
// below worstDist(); the sets below report the next float above their bound, so a point
// exactly at the bound is offered and the bound is inclusive, as point_index.hpp states.
inline float inclusive(float d2) {
  return std::nextafter(d2, std::numeric_limits<float>::infinity());
}

// nanoflann result set that keeps only the single nearest point within a radius, so the
// search prunes with the correspondence bound from the start.
class BoundedNearest {
 public:
  using DistanceType = float;
  using IndexType = std::uint32_t;
  explicit BoundedNearest(float max_d2) : best_(max_d2) {}
  std::size_t size() const { return found_ ? 1 : 0; }
  bool full() const { return found_; }
  bool addPoint(float d2, std::uint32_t i) {
    if (d2 <= best_) {
      best_ = d2;
      index_ = i;
      found_ = true;
    }
    return true;
  }
  float worstDist() const { return inclusive(best_); }
  float distance2() const { return best_; }
  std::uint32_t index() const { return index_; }

 private:
  float best_;
  std::uint32_t index_ = 0;
  bool found_ = false;
};

// nanoflann result set that collects the points within a radius (inclusive) into a fixed
// buffer and stops the search once it overflows.
class BoundedWithin {
 public:
  using DistanceType = float;
  using IndexType = std::uint32_t;
  BoundedWithin(float r2, std::uint32_t* out, int capacity) : r2_(r2), out_(out), cap_(capacity) {}
  std::size_t size() const { return static_cast<std::size_t>(n_); }
  bool full() const { return true; }
  bool addPoint(float d2, std::uint32_t i) {
    if (d2 > r2_) return true;
    if (n_ == cap_) {
      ++n_;
      return false;  // overflow: stop the search
    }
    out_[n_++] = i;
    return true;
  }
  float worstDist() const { return n_ > cap_ ? 0.f : inclusive(r2_); }
  int count() const { return n_; }

 private:
  float r2_;
  std::uint32_t* out_;
  int cap_;
  int n_ = 0;
};

// nanoflann result set that only counts the points within a radius (inclusive).
class CountWithin {
 public:
  using DistanceType = float;
  using IndexType = std::uint32_t;
  explicit CountWithin(float r2) : r2_(r2) {}
  std::size_t size() const { return n_; }
  bool full() const { return true; }
  bool addPoint(float d2, std::uint32_t) {
    if (d2 <= r2_) ++n_;
    return true;
  }
  float worstDist() const { return inclusive(r2_); }

 private:
  float r2_;
  std::size_t n_ = 0;
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
                                                 CloudAdaptor, 3, std::uint32_t>;

}  // namespace

struct KdTree3f::Impl {
  CloudAdaptor adaptor;
  Tree tree;
  explicit Impl(const std::vector<Eigen::Vector3f>& p)
      : adaptor{p}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    checkPointIndexSize(p.size(), "KdTree3f");
    tree.buildIndex();
  }
};

KdTree3f::KdTree3f(const std::vector<Eigen::Vector3f>& points)
    : impl_(std::make_unique<Impl>(points)) {}
KdTree3f::~KdTree3f() = default;

bool KdTree3f::nearest(const Eigen::Vector3f& q, float max_distance_m, std::uint32_t* index,
                       float* distance2) const {
  if (impl_->adaptor.pts.empty() || !q.allFinite()) return false;
  BoundedNearest rs(max_distance_m * max_distance_m);
  impl_->tree.findNeighbors(rs, q.data(), nanoflann::SearchParams(32, 0.f, false));
  if (!rs.full()) return false;
  *index = rs.index();
  *distance2 = rs.distance2();
  return true;
}

int KdTree3f::within(const Eigen::Vector3f& q, float radius_m, std::uint32_t* indices,
                     int capacity) const {
  if (impl_->adaptor.pts.empty() || !q.allFinite()) return 0;
  BoundedWithin rs(radius_m * radius_m, indices, capacity);
  impl_->tree.findNeighbors(rs, q.data(), nanoflann::SearchParams(32, 0.f, false));
  return rs.count();
}

std::size_t KdTree3f::countWithin(const Eigen::Vector3f& q, float radius_m) const {
  if (impl_->adaptor.pts.empty() || !q.allFinite()) return 0;
  CountWithin rs(radius_m * radius_m);
  impl_->tree.findNeighbors(rs, q.data(), nanoflann::SearchParams(32, 0.f, false));
  return rs.size();
}

std::size_t KdTree3f::size() const { return impl_->adaptor.pts.size(); }

int KdTree3f::knn(const Eigen::Vector3f& q, int k, std::uint32_t* indices,
                  float* distances2) const {
  if (impl_->adaptor.pts.empty() || k <= 0 || !q.allFinite()) return 0;
  nanoflann::KNNResultSet<float, std::uint32_t, std::size_t> rs(static_cast<std::size_t>(k));
  rs.init(indices, distances2);
  impl_->tree.findNeighbors(rs, q.data(), nanoflann::SearchParams(32, 0.f, true));
  return static_cast<int>(rs.size());
}

static_assert(KnnPointIndex3f<KdTree3f>);

}  // namespace wl
