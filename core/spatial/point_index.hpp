#pragma once
// The nearest-neighbour queries of Waterline, stated once. A point index is built once
// over a set of float points and then queried from many threads at a time:
//
//   nearest(q, r, &index, &d2)     the point p nearest to q with |p - q| <= r (inclusive):
//                                  its index in the input and |p - q|^2; false when no
//                                  point lies within r. Exact up to ties in distance.
//   within(q, r, indices, cap)     every point with |p - q| <= r (inclusive), in no
//                                  particular order: stores up to cap indices and returns
//                                  how many there are, or cap + 1 as soon as there are
//                                  more (the search stops: an overflow is reported, never
//                                  truncated silently).
//   knn(q, k, indices, d2)         the min(k, size) nearest points, nearest first
//                                  (KdTree3f only).
//   size()                         the number of points.
//
// A query point that is not finite finds nothing. Indices are 32-bit: an index holds at
// most 2^32 - 1 points (the constructor refuses more).
//
// Two implementations: KdTree3f (kd_tree.hpp, nanoflann) for k nearest (the PCA normals,
// ball-pivoting's spacing, point-to-point distances) and NearestTree3f (nearest_tree.hpp)
// for the ICP correspondences, where it is faster (docs/registration.md).
#include <Eigen/Core>
#include <concepts>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace wl {

template <class T>
concept PointIndex3f = requires(const T& t, const Eigen::Vector3f& q, float r, std::uint32_t* idx,
                                float* d2, int cap) {
  { t.nearest(q, r, idx, d2) } -> std::same_as<bool>;
  { t.within(q, r, idx, cap) } -> std::same_as<int>;
  { t.size() } -> std::convertible_to<std::size_t>;
};

template <class T>
concept KnnPointIndex3f = PointIndex3f<T> &&
    requires(const T& t, const Eigen::Vector3f& q, int k, std::uint32_t* idx, float* d2) {
  { t.knn(q, k, idx, d2) } -> std::same_as<int>;
};

// Refuses point sets that 32-bit indices cannot address.
inline void checkPointIndexSize(std::size_t n, const char* what) {
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw std::length_error(std::string(what) + ": " + std::to_string(n) +
                            " points, more than a 32-bit index addresses");
}

}  // namespace wl
