#include "core/mapping/map_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/common/error.hpp"
#include "core/geometry/voxel_key.hpp"

namespace wl {

MapAccumulator::MapAccumulator(double cell_size_m) : cell_size_m_(cell_size_m) {
  if (!(cell_size_m > 0)) throw UsageError("MapAccumulator: cell size must be positive");
}

void MapAccumulator::add(const PointCloud& scan, const Pose& sensor_to_map) {
  const float inv = static_cast<float>(1.0 / cell_size_m_);
  const Eigen::Matrix3f R = sensor_to_map.linear().cast<float>();
  const Eigen::Vector3f b = sensor_to_map.translation().cast<float>();
  const bool inten = scan.hasIntensity();
  has_intensity_ = has_intensity_ || inten;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3f p = R * scan.points[i] + b;
    if (!p.allFinite()) continue;
    const VoxelKey k = voxelKeyOf(p, inv);
    if (!voxelKeyInRange(k)) continue;
    Cell& c = cells_[packVoxelKey(k)];
    c.sum += p.cast<double>();
    if (inten) c.intensity += scan.intensity[i];
    ++c.count;
  }
}

PointCloud MapAccumulator::cloud() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(cells_.size());
  for (const auto& kv : cells_) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  PointCloud out;
  out.reserve(keys.size());
  if (has_intensity_) out.intensity.reserve(keys.size());
  for (std::uint64_t k : keys) {
    const Cell& c = cells_.at(k);
    out.points.push_back((c.sum / c.count).cast<float>());
    if (has_intensity_) out.intensity.push_back(static_cast<float>(c.intensity / c.count));
  }
  return out;
}

}  // namespace wl
