#include "core/surface/point_grid.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"

namespace wl::surface {
namespace {

constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();
constexpr int kBits = 21;  // per axis: up to 2^21 cells

std::uint64_t hashKey(std::uint64_t k) {
  // splitmix64 finaliser: cell keys are highly regular, the table needs them spread.
  k ^= k >> 30;
  k *= 0xbf58476d1ce4e5b9ULL;
  k ^= k >> 27;
  k *= 0x94d049bb133111ebULL;
  return k ^ (k >> 31);
}

struct SortItem {
  std::uint64_t block, cell;
  int index;
};

}  // namespace

std::uint64_t PointGrid::key(const Eigen::Vector3i& c) {
  return (std::uint64_t(std::uint32_t(c.x())) << (2 * kBits)) |
         (std::uint64_t(std::uint32_t(c.y())) << kBits) | std::uint64_t(std::uint32_t(c.z()));
}

Eigen::Vector3i PointGrid::cellOf(const Eigen::Vector3f& p) const {
  const Eigen::Vector3f q = (p - origin_) / cell_m_;
  return {int(std::floor(q.x())), int(std::floor(q.y())), int(std::floor(q.z()))};
}

PointGrid::PointGrid(const std::vector<Eigen::Vector3f>& points, float cell_m, int block_cells)
    : points_(&points), cell_m_(cell_m), block_cells_(std::max(1, block_cells)) {
  if (!(cell_m > 0.f)) throw UsageError("PointGrid: cell size must be positive");
  const std::size_t n = points.size();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (const auto& p : points) {
    if (!p.allFinite()) throw UsageError("PointGrid: non-finite point coordinate");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (n == 0) lo = hi = Eigen::Vector3f::Zero();
  // One empty cell of margin so neighbour coordinates stay non-negative.
  origin_ = lo - Eigen::Vector3f::Constant(cell_m_);
  const Eigen::Vector3f span = (hi - origin_) / cell_m_;
  if (span.maxCoeff() >= float((1 << kBits) - 2))
    throw UsageError("PointGrid: cloud extent / radius too large (more than 2 million cells per axis)");

  std::vector<SortItem> items(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    const Eigen::Vector3i c = cellOf(points[i]);
    items[i] = {key(c / block_cells_), key(c), int(i)};
  });
  tbb::parallel_sort(items.begin(), items.end(), [](const SortItem& a, const SortItem& b) {
    return a.block != b.block ? a.block < b.block : (a.cell != b.cell ? a.cell < b.cell : a.index < b.index);
  });
  order_.resize(n);
  block_of_.resize(n);
  std::size_t cells = 0;
  block_begin_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    order_[i] = items[i].index;
    if (i == 0 || items[i].block != items[i - 1].block) block_begin_.push_back(std::uint32_t(i));
    if (i == 0 || items[i].cell != items[i - 1].cell) ++cells;
    block_of_[items[i].index] = int(block_begin_.size() - 1);
  }
  block_begin_.push_back(std::uint32_t(n));

  const std::size_t cap = std::bit_ceil(std::max<std::size_t>(16, cells * 2));
  table_.assign(cap, Slot{kEmpty, 0, 0, kNoCell});
  mask_ = cap - 1;
  std::vector<Eigen::Vector3i> cell_coord;
  cell_coord.reserve(cells);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && items[j].cell == items[i].cell) ++j;
    std::uint64_t h = hashKey(items[i].cell) & mask_;
    while (table_[h].key != kEmpty) h = (h + 1) & mask_;
    table_[h] = Slot{items[i].cell, std::uint32_t(i), std::uint32_t(j), std::uint32_t(cell_coord.size())};
    cell_coord.push_back(cellOf(points[std::size_t(items[i].index)]));
    i = j;
  }
  sorted_.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { sorted_[i] = points[std::size_t(order_[i])]; });
  around_.resize(cell_coord.size() * 27);
  tbb::parallel_for(std::size_t(0), cell_coord.size(), [&](std::size_t id) {
    int j = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) around_[id * 27 + std::size_t(j++)] = cellRange(cell_coord[id] + Eigen::Vector3i(dx, dy, dz));
  });
}

std::uint32_t PointGrid::cellId(const Eigen::Vector3i& c) const {
  if ((c.array() < 0).any()) return kNoCell;
  const std::uint64_t k = key(c);
  std::uint64_t h = hashKey(k) & mask_;
  while (true) {
    const Slot& s = table_[h];
    if (s.key == k) return s.id;
    if (s.key == kEmpty) return kNoCell;
    h = (h + 1) & mask_;
  }
}

std::pair<std::uint32_t, std::uint32_t> PointGrid::cellRange(const Eigen::Vector3i& c) const {
  if ((c.array() < 0).any()) return {0, 0};
  const std::uint64_t k = key(c);
  std::uint64_t h = hashKey(k) & mask_;
  while (true) {
    const Slot& s = table_[h];
    if (s.key == k) return {s.begin, s.end};
    if (s.key == kEmpty) return {0, 0};
    h = (h + 1) & mask_;
  }
}

bool PointGrid::neighbourhoodInsideBlock(int point) const {
  const Eigen::Vector3i c = cellOf((*points_)[point]);
  const Eigen::Vector3i b = c / block_cells_;
  for (int axis = 0; axis < 3; ++axis) {
    if ((c[axis] - 1) / block_cells_ != b[axis] || (c[axis] + 1) / block_cells_ != b[axis]) return false;
  }
  return true;
}

}  // namespace wl::surface
