#pragma once
// Uniform hashed grid over a fixed point set for fixed-radius neighbour queries, as in
// Bernardini et al. 1999 (Sec. 5): with cells of side >= the query radius, a query needs
// only the 27 cells around the query point. Cells are grouped in cubic blocks of
// block_cells^3 cells; the sorted order lists the points block by block (then cell by
// cell), so each block's points are one contiguous range (used for the parallel BPA).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace wl::surface {

class PointGrid {
 public:
  // cell_m > 0; block_cells >= 1. The points must outlive the grid.
  PointGrid(const std::vector<Eigen::Vector3f>& points, float cell_m, int block_cells);

  float cellSize() const { return cell_m_; }
  // Calls f(index) for every point in the 27 cells around p (a superset of the points
  // within cellSize() of p).
  template <class F>
  void forEachNear(const Eigen::Vector3f& p, F&& f) const {
    const Eigen::Vector3i c = cellOf(p);
    const std::uint32_t id = cellId(c);
    if (id != kNoCell) {  // cached ranges of the 27 cells around a non-empty cell
      const Range* r = &around_[std::size_t(id) * 27];
      for (int j = 0; j < 27; ++j)
        for (std::uint32_t i = r[j].first; i < r[j].second; ++i) f(order_[i], sorted_[i]);
      return;
    }
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Range range = cellRange(c + Eigen::Vector3i(dx, dy, dz));
          for (std::uint32_t i = range.first; i < range.second; ++i) f(order_[i], sorted_[i]);
        }
  }
  // Calls f(index, squared distance) for the points strictly within radius_m of p
  // (radius_m <= cellSize()).
  template <class F>
  void forEachWithin(const Eigen::Vector3f& p, float radius_m, F&& f) const {
    const float r2 = radius_m * radius_m;
    forEachNear(p, [&](int i, const Eigen::Vector3f& q) {
      const float d2 = (q - p).squaredNorm();
      if (d2 < r2) f(i, d2);
    });
  }

  std::size_t blockCount() const { return block_begin_.size() - 1; }
  std::span<const int> blockPoints(std::size_t b) const {
    return {order_.data() + block_begin_[b], order_.data() + block_begin_[b + 1]};
  }
  int blockOf(int point) const { return block_of_[point]; }
  // Whether p's 27-cell neighbourhood lies inside point's own block.
  bool neighbourhoodInsideBlock(int point) const;
  const std::vector<int>& order() const { return order_; }

 private:
  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const;
  using Range = std::pair<std::uint32_t, std::uint32_t>;
  static constexpr std::uint32_t kNoCell = 0xffffffffu;
  Range cellRange(const Eigen::Vector3i& c) const;
  std::uint32_t cellId(const Eigen::Vector3i& c) const;
  static std::uint64_t key(const Eigen::Vector3i& c);

  const std::vector<Eigen::Vector3f>* points_;
  float cell_m_;
  int block_cells_;
  Eigen::Vector3f origin_;
  std::vector<int> order_;                 // points sorted by (block, cell)
  std::vector<Eigen::Vector3f> sorted_;    // their positions, in that order (contiguous scans)
  std::vector<Range> around_;              // per cell id: the ranges of its 27 neighbour cells
  std::vector<std::uint32_t> block_begin_; // block b = order_[block_begin_[b], block_begin_[b+1])
  std::vector<int> block_of_;              // per point
  struct Slot {
    std::uint64_t key;
    std::uint32_t begin, end, id;
  };
  std::vector<Slot> table_;  // open addressing, power-of-two size
  std::uint64_t mask_ = 0;
};

}  // namespace wl::surface
