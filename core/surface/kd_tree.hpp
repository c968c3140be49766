#pragma once
// nanoflann k-d tree over a std::vector<Eigen::Vector3f> (internal to core/surface).
#include <Eigen/Core>
#include <nanoflann.hpp>
#include <vector>

namespace wl::surface {

struct VectorCloudAdaptor {
  const std::vector<Eigen::Vector3f>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return pts[i][int(dim)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};

using KdTree3f = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, VectorCloudAdaptor>,
                                                     VectorCloudAdaptor, 3, std::size_t>;

// Holds the adaptor and the built index.
class PointKdTree {
 public:
  explicit PointKdTree(const std::vector<Eigen::Vector3f>& pts)
      : adaptor_{pts}, tree_(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    tree_.buildIndex();
  }
  const KdTree3f& tree() const { return tree_; }
  // Nearest point: index and squared distance; false for an empty set.
  bool nearest(const Eigen::Vector3f& q, std::size_t& index, float& d2) const {
    if (adaptor_.pts.empty()) return false;
    return tree_.knnSearch(q.data(), 1, &index, &d2) == 1;
  }

 private:
  VectorCloudAdaptor adaptor_;
  KdTree3f tree_;
};

}  // namespace wl::surface
