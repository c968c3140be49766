#include "core/registration/voxel_grid.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/common/error.hpp"
#include "core/geometry/voxel_key.hpp"

namespace wl {
namespace {

struct KeyedIndex {
  std::uint64_t key;
  std::uint32_t index;
  bool operator<(const KeyedIndex& o) const {
    return key < o.key || (key == o.key && index < o.index);
  }
};

constexpr std::size_t kGrain = 4096;

[[noreturn]] void throwOutOfRange(double cell_size_m) {
  throw UsageError("voxelDownsample: a point lies more than 2^20 cells (" +
                   std::to_string(kVoxelKeyLimit * cell_size_m) +
                   " m) from the origin; use a larger cell size or recentre the cloud");
}

// Stable LSD radix sort of (key, index) pairs by key, 11 bits per pass: from index order
// it yields the (key, index) order of a comparison sort in O(n) per pass.
void radixSortByKey(std::vector<KeyedIndex>& v, std::uint64_t max_key) {
  constexpr int kBits = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kBits;
  int bits = 0;
  while (bits < 64 && (max_key >> bits) != 0) ++bits;
  std::vector<KeyedIndex> tmp(v.size());
  std::vector<std::size_t> count(kBuckets);
  for (int shift = 0; shift < bits; shift += kBits) {
    std::fill(count.begin(), count.end(), 0);
    for (const KeyedIndex& k : v) ++count[(k.key >> shift) & (kBuckets - 1)];
    std::size_t sum = 0;
    for (std::size_t& c : count) {
      const std::size_t n = c;
      c = sum;
      sum += n;
    }
    for (const KeyedIndex& k : v) tmp[count[(k.key >> shift) & (kBuckets - 1)]++] = k;
    v.swap(tmp);
  }
}

// The finite points as (cell key, index) sorted by (key, index); keys are packVoxelKey
// order. Within the bounding box of the occupied cells a key is re-packed densely
// (x, then y, then z, so the order is the same) into few bits for the radix sort.
std::vector<KeyedIndex> sortedByCell(const PointCloud& cloud, float inv, double cell_size_m) {
  const std::size_t n = cloud.size();
  const float lim = static_cast<float>(kVoxelKeyLimit);
  // Pass 1: the bounding box of the occupied cells (cells are recomputed in pass 2 rather
  // than stored: cheaper than a fresh per-point buffer).
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  std::size_t valid = 0;
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3f c = (p * inv).array().floor();
    if (c.cwiseAbs().maxCoeff() > lim) throwOutOfRange(cell_size_m);
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
    ++valid;
  }
  std::vector<KeyedIndex> keyed;
  keyed.reserve(valid);
  if (valid == 0) return keyed;
  const Eigen::Vector3i lo_i = lo.cast<int>();
  // extent <= 2^21 per axis, so the dense key fits in 63 bits.
  const Eigen::Matrix<std::uint64_t, 3, 1> extent =
      (hi.cast<int>() - lo_i).cast<std::uint64_t>() + Eigen::Matrix<std::uint64_t, 3, 1>::Ones();
  const std::uint64_t ny = extent.y(), nz = extent.z();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite()) continue;
    const Eigen::Vector3i d = Eigen::Vector3f((p * inv).array().floor()).cast<int>() - lo_i;
    const std::uint64_t key =
        (static_cast<std::uint64_t>(d.x()) * ny + static_cast<std::uint64_t>(d.y())) * nz +
        static_cast<std::uint64_t>(d.z());
    keyed.push_back({key, static_cast<std::uint32_t>(i)});
  }
  radixSortByKey(keyed, extent.x() * ny * nz - 1);
  return keyed;
}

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
    throw UsageError("voxelDownsample: cell size out of float range: " +
                     std::to_string(cell_size_m));

  // 1-2. Points ordered by (cell key, index): equal cells become runs in input order, so
  // every centroid sums its points in the same order whatever the sort.
  std::vector<KeyedIndex> keyed = sortedByCell(cloud, inv, cell_size_m);
  const std::size_t valid = keyed.size();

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
                        if (!out.intensity.empty())
                          out.intensity[c] = static_cast<float>(isum / cnt);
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
