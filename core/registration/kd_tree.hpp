#pragma once
// A static 3-D k-d tree over float points (nanoflann), built once and queried from many
// threads. nanoflann stays out of the public headers.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

namespace wl {

class KdTree3f {
 public:
  // Keeps a reference to points: they must outlive the tree and not change.
  explicit KdTree3f(const std::vector<Eigen::Vector3f>& points);
  ~KdTree3f();
  KdTree3f(const KdTree3f&) = delete;
  KdTree3f& operator=(const KdTree3f&) = delete;

  // Nearest point within max_distance_m (inclusive); false if none. Thread-safe.
  bool nearest(const Eigen::Vector3f& q, float max_distance_m, std::uint32_t* index,
               float* distance2) const;
  // Up to k nearest points (sorted by distance); returns how many were found.
  int knn(const Eigen::Vector3f& q, int k, std::uint32_t* indices, float* distances2) const;
  // Every point closer than radius_m, in no particular order: stores up to capacity
  // indices and returns how many there are, or capacity + 1 as soon as there are more.
  int within(const Eigen::Vector3f& q, float radius_m, std::uint32_t* indices, int capacity) const;
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wl
