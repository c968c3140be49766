#include "core/registration/voxel_grid.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/common/error.hpp"
#include "core/registration/voxel_key.hpp"

namespace wl {
namespace {

struct KeyedIndex {
  std::uint64_t key;
  std::uint32_t index;
  bool operator<(const KeyedIndex& o) const {
    return key < o.key || (key == o.key && index < o.index);
  }
};

constexpr std::uint64_t kSkip = std::numeric_limits<std::uint64_t>::max();
constexpr std::size_t kGrain = 4096;

}  // namespace

PointCloud voxelDownsample(const PointCloud& cloud, double cell_size_m,
                           VoxelDownsampleStats* stats) {
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
    throw UsageError("voxelDownsample: cell size must be a positive number of metres, got " +
                     std::to_string(cell_size_m));
  cloud.checkConsistent();
  const std::size_t n = cloud.size();
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw UsageError("voxelDownsample: more than 2^32 points in one cloud");
  // Cell index = floor(x * (1/s)) in float, exactly as pcl::VoxelGrid computes it, so
  // both assign every point to the same cell (tests/registration checks this).
  const float inv = 1.0f / static_cast<float>(cell_size_m);
  if (!std::isfinite(inv) || !(inv > 0.f))
    throw UsageError("voxelDownsample: cell size out of float range: " + std::to_string(cell_size_m));

  // 1. Packed cell key per point (parallel); non-finite points are marked kSkip.
  std::vector<KeyedIndex> keyed(n);
  bool out_of_range = false;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      bool bad = false;
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const Eigen::Vector3f& p = cloud.points[i];
                        keyed[i].index = static_cast<std::uint32_t>(i);
                        if (!p.allFinite()) {
                          keyed[i].key = kSkip;
                          continue;
                        }
                        const Eigen::Vector3f c = (p * inv).array().floor();
                        if (c.cwiseAbs().maxCoeff() > static_cast<float>(kVoxelKeyLimit)) {
                          bad = true;
                          keyed[i].key = kSkip;
                          continue;
                        }
                        keyed[i].key = packVoxelKey(c.cast<int>());
                      }
                      if (bad) out_of_range = true;  // benign: only ever set to true
                    });
  if (out_of_range)
    throw UsageError("voxelDownsample: a point lies more than 2^20 cells (" +
                     std::to_string(kVoxelKeyLimit * cell_size_m) +
                     " m) from the origin; use a larger cell size or recentre the cloud");

  // 2. Sort by (key, index): equal cells become runs; kSkip sorts last.
  tbb::parallel_sort(keyed.begin(), keyed.end());
  std::size_t valid = n;
  while (valid > 0 && keyed[valid - 1].key == kSkip) --valid;

  // 3. Run starts.
  std::vector<std::size_t> starts;
  starts.reserve(valid / 2 + 1);
  for (std::size_t i = 0; i < valid; ++i)
    if (i == 0 || keyed[i].key != keyed[i - 1].key) starts.push_back(i);
  const std::size_t cells = starts.size();
  starts.push_back(valid);

  // 4. One centroid per run (parallel over cells).
  PointCloud out;
  out.timestamp_s = cloud.timestamp_s;
  out.points.resize(cells);
  if (cloud.hasIntensity()) out.intensity.resize(cells);
  if (cloud.hasNormals()) out.normals.resize(cells);
  if (cloud.hasSource()) out.source.resize(cells);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, kGrain / 8),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        const std::size_t b = starts[c], e = starts[c + 1];
                        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                        double isum = 0.0;
                        Eigen::Vector3d nsum = Eigen::Vector3d::Zero();
                        for (std::size_t k = b; k < e; ++k) {
                          const std::uint32_t i = keyed[k].index;
                          sum += cloud.points[i].cast<double>();
                          if (!out.intensity.empty()) isum += cloud.intensity[i];
                          if (!out.normals.empty()) nsum += cloud.normals[i].cast<double>();
                        }
                        const double cnt = static_cast<double>(e - b);
                        out.points[c] = (sum / cnt).cast<float>();
                        if (!out.intensity.empty()) out.intensity[c] = static_cast<float>(isum / cnt);
                        if (!out.normals.empty()) {
                          const double len = nsum.norm();
                          out.normals[c] = len > 1e-12 ? Eigen::Vector3f((nsum / len).cast<float>())
                                                       : Eigen::Vector3f::Zero();
                        }
                        if (!out.source.empty()) out.source[c] = cloud.source[keyed[b].index];
                      }
                    });
  if (stats) {
    stats->input_points = n;
    stats->skipped_non_finite = n - valid;
    stats->occupied_cells = cells;
  }
  return out;
}

}  // namespace wl
