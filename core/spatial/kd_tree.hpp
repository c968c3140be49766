#pragma once
// KdTree3f: a static 3-D k-d tree over float points (nanoflann, leaf size 16), with the
// queries of point_index.hpp, k nearest included. nanoflann stays out of this header.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/spatial/point_index.hpp"

namespace wl {

class KdTree3f {
 public:
  // Keeps a reference to points: they must outlive the tree and not change.
  explicit KdTree3f(const std::vector<Eigen::Vector3f>& points);
  ~KdTree3f();
  KdTree3f(const KdTree3f&) = delete;
  KdTree3f& operator=(const KdTree3f&) = delete;

  bool nearest(const Eigen::Vector3f& q, float max_distance_m, std::uint32_t* index,
               float* distance2) const;
  int knn(const Eigen::Vector3f& q, int k, std::uint32_t* indices, float* distances2) const;
  int within(const Eigen::Vector3f& q, float radius_m, std::uint32_t* indices, int capacity) const;
  // How many points lie within radius_m of q (inclusive), without a limit.
  std::size_t countWithin(const Eigen::Vector3f& q, float radius_m) const;
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wl
