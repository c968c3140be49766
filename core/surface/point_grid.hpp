#pragma once
// Uniform grid over a fixed point set for fixed-radius neighbour queries, as in
// Bernardini et al. 1999 (Sec. 5): with cells of side >= the query radius, a query needs
// only the 27 cells around the query point. Cells are grouped in cubic blocks of
// block_cells^3 cells; the sorted order lists the points block by block (then cell by
// cell), so each block's points are one contiguous range (used for the parallel BPA).
//
// Layout (no hash table): one 64-bit key per cell packs (block, cell within block), the
// points are sorted by it, and the occupied cells form one sorted key array, so a cell
// is found by binary search inside its block, and a neighbour of a cell of the same
// block by a short galloping search from that cell. Positions (and normals, when
// given) are copied in the grid order, so a query reads a few contiguous runs of memory:
// the z-neighbour cells of one block are adjacent in the order and are cached as one
// run (9 runs per cell away from block faces).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace wl::surface {

class PointGrid {
 public:
  // cell_m > 0; block_cells >= 1. The points must outlive the grid. normals: empty, or
  // one per point (then sortedNormals() holds them in the grid order). Throws
  // UsageError for non-finite points or an extent too large for the cell size.
  PointGrid(const std::vector<Eigen::Vector3f>& points, float cell_m, int block_cells,
            const std::vector<Eigen::Vector3f>& normals = {});

  float cellSize() const { return cell_m_; }
  // Calls f(index, position) for every point in the 27 cells around p (a superset of the
  // points within cellSize() of p).
  template <class F>
  void forEachNear(const Eigen::Vector3f& p, F&& f) const {
    forEachRunNear(p, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t i = begin; i < end; ++i) f(order_[i], sorted_[i]);
    });
  }
  // Calls f(begin, end) for runs of grid slots (indices into order(), sortedPoints(),
  // sortedNormals()) that together hold exactly the points of the 27 cells around p.
  template <class F>
  void forEachRunNear(const Eigen::Vector3f& p, F&& f) const {
    const Eigen::Vector3i c = cellOf(p);
    const std::uint32_t id = findCell(c);
    if (id != kNoCell) {  // cached runs of the 27 cells around a non-empty cell
      for (std::uint32_t r = around_begin_[id]; r < around_begin_[id + 1]; ++r)
        f(around_[r].first, around_[r].second);
      return;
    }
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::uint32_t n = findCell(c + Eigen::Vector3i(dx, dy, dz));
          if (n != kNoCell) f(cell_begin_[n], cell_begin_[n + 1]);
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
  const std::vector<Eigen::Vector3f>& sortedPoints() const { return sorted_; }
  const std::vector<Eigen::Vector3f>& sortedNormals() const { return sorted_normals_; }
  // Renumbers the points to the grid order: afterwards point i is sortedPoints()[i]
  // (renumbered_points must hold exactly that and outlive the grid) and order() is the
  // identity. Returns the former index of each point.
  std::vector<int> renumber(const std::vector<Eigen::Vector3f>& renumbered_points);

 private:
  using Range = std::pair<std::uint32_t, std::uint32_t>;
  static constexpr std::uint32_t kNoCell = 0xffffffffu;
  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const;
  // Packed key of a cell (coordinates within [0, limit_]), and its inverse.
  std::uint64_t packCell(const Eigen::Vector3i& c) const;
  Eigen::Vector3i unpackCell(std::uint64_t key) const;
  // Index of the occupied cell c, or kNoCell; hint: an occupied cell of the same block
  // near c (galloping search from there), or kNoCell.
  std::uint32_t findCell(const Eigen::Vector3i& c, std::uint32_t hint = kNoCell) const;
  // The constructor's steps: the grid's origin, extent and key layout from the points'
  // bounds; the points sorted by cell into blocks and cells; the 27-cell neighbour runs.
  void setExtent(const std::vector<Eigen::Vector3f>& points);
  void sortIntoCells(const std::vector<Eigen::Vector3f>& points,
                     const std::vector<Eigen::Vector3f>& normals);
  void buildNeighbourRuns();

  const std::vector<Eigen::Vector3f>* points_;
  float cell_m_;
  int block_cells_;
  int local_bits_ = 0, block_bits_ = 0;  // bits per axis of the packed key
  Eigen::Vector3i limit_;                // largest valid cell coordinate per axis
  Eigen::Vector3f origin_;
  std::vector<int> order_;               // points sorted by (block, cell)
  std::vector<Eigen::Vector3f> sorted_;  // their positions, in that order (contiguous scans)
  std::vector<Eigen::Vector3f> sorted_normals_;  // and their normals (if given)
  std::vector<std::uint32_t> block_begin_;  // block b = order_[block_begin_[b], block_begin_[b+1])
  std::vector<int> block_of_;               // per point
  std::vector<std::uint64_t> cell_key_;     // occupied cells, sorted
  std::vector<std::uint32_t> cell_begin_;   // cell c = slots [cell_begin_[c], cell_begin_[c+1])
  std::vector<std::uint64_t> block_key_;    // per block, sorted
  std::vector<std::uint32_t> block_cell_begin_;  // block b = cells [.. [b], .. [b+1])
  std::vector<std::uint32_t> cell_block_;        // per cell: its block
  std::vector<Range> around_;  // runs covering the 27 neighbour cells of each cell
  std::vector<std::uint32_t>
      around_begin_;  // cell c = around_[around_begin_[c], around_begin_[c+1])
};

}  // namespace wl::surface
