#include "core/surface/cell_thinning.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/geometry/voxel_key.hpp"

namespace wl {
namespace {

constexpr std::int64_t kOffset = std::int64_t(1) << 20;  // packVoxelKey's 21 bits per axis

}  // namespace

CellThinning::CellThinning(double cell_m) : cell_m_(cell_m), inv_cell_(1.0 / cell_m) {
  if (!(cell_m > 0) || !std::isfinite(cell_m))
    throw UsageError("CellThinning: the cell size must be positive and finite");
}

void CellThinning::add(const Eigen::Vector3f& p, const Eigen::Vector3f& view_dir) {
  VoxelKey cell;
  for (int a = 0; a < 3; ++a) {
    const double q = std::floor(double(p[a]) * inv_cell_);
    if (!std::isfinite(q) || q < -double(kOffset) || q >= double(kOffset)) {
      ++skipped_;
      return;
    }
    cell[a] = static_cast<int>(q);
  }
  Acc& c = cells_[packVoxelKey(cell)];
  c.sum += p.cast<double>();
  c.dir += view_dir;
  ++c.count;
  ++added_;
}

CellThinning::Result CellThinning::result() const {
  std::vector<std::pair<std::uint64_t, const Acc*>> sorted;
  sorted.reserve(cells_.size());
  for (const auto& [k, acc] : cells_) sorted.emplace_back(k, &acc);
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  Result r;
  r.points.reserve(sorted.size());
  r.view_dirs.reserve(sorted.size());
  r.counts.reserve(sorted.size());
  for (const auto& [k, acc] : sorted) {
    r.points.push_back((acc->sum / double(acc->count)).cast<float>());
    r.view_dirs.push_back(acc->dir);
    r.counts.push_back(acc->count);
  }
  return r;
}

}  // namespace wl
