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

constexpr int kMaxCellsBits = 21;  // per axis: up to 2^21 cells

int bitsFor(std::uint64_t max_value) { return max_value == 0 ? 0 : int(std::bit_width(max_value)); }

struct SortItem {
  std::uint64_t key;
  std::uint32_t index;
};

}  // namespace

Eigen::Vector3i PointGrid::cellOf(const Eigen::Vector3f& p) const {
  const Eigen::Vector3f q = (p - origin_) / cell_m_;
  return {int(std::floor(q.x())), int(std::floor(q.y())), int(std::floor(q.z()))};
}

std::uint64_t PointGrid::packCell(const Eigen::Vector3i& c) const {
  const std::uint64_t b = std::uint64_t(block_cells_);
  const std::uint64_t x = std::uint64_t(c.x()), y = std::uint64_t(c.y()), z = std::uint64_t(c.z());
  const std::uint64_t block = ((x / b) << (2 * block_bits_)) | ((y / b) << block_bits_) | (z / b);
  const std::uint64_t local = ((x % b) << (2 * local_bits_)) | ((y % b) << local_bits_) | (z % b);
  return (block << (3 * local_bits_)) | local;
}

Eigen::Vector3i PointGrid::unpackCell(std::uint64_t key) const {
  const std::uint64_t lmask = (std::uint64_t(1) << local_bits_) - 1,
                      bmask = (std::uint64_t(1) << block_bits_) - 1;
  const std::uint64_t block = key >> (3 * local_bits_);
  const int b = block_cells_;
  return {int((block >> (2 * block_bits_)) & bmask) * b + int((key >> (2 * local_bits_)) & lmask),
          int((block >> block_bits_) & bmask) * b + int((key >> local_bits_) & lmask),
          int(block & bmask) * b + int(key & lmask)};
}

std::uint32_t PointGrid::findCell(const Eigen::Vector3i& c, std::uint32_t hint) const {
  if ((c.array() < 0).any() || (c.array() > limit_.array()).any()) return kNoCell;
  const std::uint64_t key = packCell(c), block = key >> (3 * local_bits_);
  const std::uint64_t* k = cell_key_.data();
  std::size_t first, last;
  if (hint != kNoCell && block_key_[cell_block_[hint]] == block) {
    // Galloping search from the hint inside its block: neighbours are a few cells away.
    const std::size_t i = hint, bb = block_cell_begin_[cell_block_[hint]],
                      be = block_cell_begin_[cell_block_[hint] + 1];
    if (k[i] == key) return hint;
    std::size_t step = 1;
    if (key > k[i]) {
      first = i + 1;
      while (i + step < be && k[i + step] < key) {
        first = i + step + 1;
        step <<= 1;
      }
      last = std::min(i + step + 1, be);
    } else {
      last = i;
      while (step <= i - bb && k[i - step] > key) {
        last = i - step;
        step <<= 1;
      }
      first = step <= i - bb ? i - step : bb;
    }
  } else {
    const auto bit = std::lower_bound(block_key_.begin(), block_key_.end(), block);
    if (bit == block_key_.end() || *bit != block) return kNoCell;
    const std::size_t b = std::size_t(bit - block_key_.begin());
    first = block_cell_begin_[b];
    last = block_cell_begin_[b + 1];
  }
  const std::uint64_t* it = std::lower_bound(k + first, k + last, key);
  return it != k + last && *it == key ? std::uint32_t(it - k) : kNoCell;
}

PointGrid::PointGrid(const std::vector<Eigen::Vector3f>& points, float cell_m, int block_cells,
                     const std::vector<Eigen::Vector3f>& normals)
    : points_(&points), cell_m_(cell_m), block_cells_(std::max(1, block_cells)) {
  if (!(cell_m > 0.f)) throw UsageError("PointGrid: cell size must be positive");
  if (!normals.empty() && normals.size() != points.size())
    throw UsageError("PointGrid: one normal per point is required");
  setExtent(points);
  sortIntoCells(points, normals);
  buildNeighbourRuns();
}

void PointGrid::setExtent(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (const auto& p : points) {
    if (!p.allFinite()) throw UsageError("PointGrid: non-finite point coordinate");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (points.empty()) lo = hi = Eigen::Vector3f::Zero();
  // One empty cell of margin so neighbour coordinates stay non-negative.
  origin_ = lo - Eigen::Vector3f::Constant(cell_m_);
  const Eigen::Vector3f span = (hi - origin_) / cell_m_;
  if (span.maxCoeff() >= float((1 << kMaxCellsBits) - 2))
    throw UsageError(
        "PointGrid: cloud extent / radius too large (more than 2 million cells per axis)");
  limit_ = cellOf(hi) + Eigen::Vector3i::Ones();
  local_bits_ = bitsFor(std::uint64_t(block_cells_ - 1));
  block_bits_ = bitsFor(std::uint64_t(limit_.maxCoeff() / block_cells_));
  if (3 * (local_bits_ + block_bits_) > 64)
    throw UsageError("PointGrid: cloud extent / radius too large for the block size");
}

void PointGrid::sortIntoCells(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<Eigen::Vector3f>& normals) {
  const std::size_t n = points.size();
  std::vector<SortItem> items(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    items[i] = {packCell(cellOf(points[i])), std::uint32_t(i)};
  });
  tbb::parallel_sort(items.begin(), items.end(), [](const SortItem& a, const SortItem& b) {
    return a.key != b.key ? a.key < b.key : a.index < b.index;
  });
  order_.resize(n);
  block_of_.resize(n);
  const int block_shift = 3 * local_bits_;
  for (std::size_t i = 0; i < n; ++i) {
    order_[i] = int(items[i].index);
    if (i == 0 || items[i].key != items[i - 1].key) {
      const std::uint64_t block = items[i].key >> block_shift;
      if (block_key_.empty() || block_key_.back() != block) {
        block_key_.push_back(block);
        block_begin_.push_back(std::uint32_t(i));
        block_cell_begin_.push_back(std::uint32_t(cell_key_.size()));
      }
      cell_key_.push_back(items[i].key);
      cell_begin_.push_back(std::uint32_t(i));
      cell_block_.push_back(std::uint32_t(block_key_.size() - 1));
    }
    block_of_[items[i].index] = int(block_key_.size() - 1);
  }
  block_begin_.push_back(std::uint32_t(n));
  block_cell_begin_.push_back(std::uint32_t(cell_key_.size()));
  cell_begin_.push_back(std::uint32_t(n));
  std::vector<SortItem>().swap(items);

  sorted_.resize(n);
  tbb::parallel_for(std::size_t(0), n,
                    [&](std::size_t i) { sorted_[i] = points[std::size_t(order_[i])]; });
  if (!normals.empty()) {
    sorted_normals_.resize(n);
    tbb::parallel_for(std::size_t(0), n,
                      [&](std::size_t i) { sorted_normals_[i] = normals[std::size_t(order_[i])]; });
  }
}

void PointGrid::buildNeighbourRuns() {
  // Runs of the 27 neighbour cells of every cell, block by block in parallel. z varies
  // fastest in the key, so the z-neighbours inside one block follow each other in the
  // order: their ranges touch and merge into one run.
  const std::size_t cells = cell_key_.size(), blocks = block_key_.size();
  around_begin_.assign(cells + 1, 0);
  std::vector<std::vector<Range>> block_runs(blocks);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, blocks, 1),
      [&](const tbb::blocked_range<std::size_t>& br) {
        for (std::size_t b = br.begin(); b != br.end(); ++b) {
          std::vector<Range>& runs = block_runs[b];
          runs.reserve(std::size_t(block_cell_begin_[b + 1] - block_cell_begin_[b]) * 10);
          for (std::uint32_t ci = block_cell_begin_[b]; ci < block_cell_begin_[b + 1]; ++ci) {
            const Eigen::Vector3i c = unpackCell(cell_key_[ci]);
            const std::size_t first = runs.size();
            for (int dx = -1; dx <= 1; ++dx)
              for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                  const std::uint32_t nc = findCell(c + Eigen::Vector3i(dx, dy, dz), ci);
                  if (nc == kNoCell) continue;
                  const Range range{cell_begin_[nc], cell_begin_[nc + 1]};
                  if (runs.size() > first && runs.back().second == range.first)
                    runs.back().second = range.second;
                  else
                    runs.push_back(range);
                }
            around_begin_[ci + 1] = std::uint32_t(runs.size() - first);
          }
        }
      });
  for (std::size_t c = 0; c < cells; ++c) around_begin_[c + 1] += around_begin_[c];
  around_.resize(around_begin_[cells]);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    std::copy(block_runs[b].begin(), block_runs[b].end(),
              around_.begin() + around_begin_[block_cell_begin_[b]]);
  });
}

std::vector<int> PointGrid::renumber(const std::vector<Eigen::Vector3f>& renumbered_points) {
  if (renumbered_points.size() != order_.size())
    throw UsageError("PointGrid::renumber: wrong point count");
  std::vector<int> former = std::move(order_);
  std::vector<int> block_of(former.size());
  order_.resize(former.size());
  tbb::parallel_for(std::size_t(0), former.size(), [&](std::size_t i) {
    block_of[i] = block_of_[std::size_t(former[i])];
    order_[i] = int(i);
  });
  block_of_ = std::move(block_of);
  points_ = &renumbered_points;
  return former;
}

bool PointGrid::neighbourhoodInsideBlock(int point) const {
  const Eigen::Vector3i c = cellOf((*points_)[point]);
  const Eigen::Vector3i b = c / block_cells_;
  for (int axis = 0; axis < 3; ++axis) {
    if ((c[axis] - 1) / block_cells_ != b[axis] || (c[axis] + 1) / block_cells_ != b[axis])
      return false;
  }
  return true;
}

}  // namespace wl::surface
