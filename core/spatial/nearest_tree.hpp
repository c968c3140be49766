#pragma once
// NearestTree3f: a static 3-D k-d tree for the nearest and within queries of
// point_index.hpp (the ICP correspondences), built once and queried from many threads.
// Exact: nearest() returns what a brute-force scan returns (ties aside). Median splits,
// points copied in leaf order (contiguous, no index indirection in the inner loop): about
// 1.4x faster than nanoflann on the coarse registration map. It answers no k-nearest
// queries: KdTree3f (nanoflann) does, so the neighbour order of the PCA normals, and hence
// the normals, stay those of nanoflann.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/spatial/point_index.hpp"

namespace wl {

class NearestTree3f {
 public:
  // Copies points (the caller's vector may change afterwards).
  explicit NearestTree3f(const std::vector<Eigen::Vector3f>& points);
  ~NearestTree3f();
  NearestTree3f(const NearestTree3f&) = delete;
  NearestTree3f& operator=(const NearestTree3f&) = delete;

  // Nearest point within max_distance_m (inclusive); false if none. Thread-safe.
  bool nearest(const Eigen::Vector3f& q, float max_distance_m, std::uint32_t* index,
               float* distance2) const;
  // Every point within radius_m (inclusive), in no particular order: stores up to capacity
  // indices and returns how many there are, or capacity + 1 as soon as there are more.
  int within(const Eigen::Vector3f& q, float radius_m, std::uint32_t* indices, int capacity) const;
  // Number of points.
  std::size_t size() const { return pts_.size(); }

 private:
  struct Node;
  struct NearestSearch;
  struct WithinSearch;
  std::uint32_t build(const std::vector<Eigen::Vector3f>& points, std::vector<std::uint32_t>& perm,
                      std::uint32_t b, std::uint32_t e);
  std::vector<Node> nodes_;
  std::vector<Eigen::Vector3f> pts_;  // in leaf order
  std::vector<std::uint32_t> index_;  // pts_[i] = points[index_[i]]
  Eigen::Vector3f root_lo_ = Eigen::Vector3f::Zero(), root_hi_ = Eigen::Vector3f::Zero();
};

}  // namespace wl
