#include "core/occupancy/scan_keys.hpp"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_scan.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/common/error.hpp"
#include "core/occupancy/grazing_guard.hpp"
#include "core/occupancy/morton.hpp"

namespace wl::occupancy_detail {

namespace {

constexpr std::size_t kPointsPerChunk = 1 << 15;  // progress/cancel granularity
constexpr std::size_t kPointsPerTask = 512;

struct Counters {
  std::uint64_t rays = 0, clipped = 0, out_of_map = 0, voxels = 0, spared = 0;
};

// Set bits of the free block minus the occupied one (or of the occupied block alone),
// written as Morton codes in ascending order.
template <typename Fn>
void forEachBit(const VoxelBitmap::Block& block, const VoxelBitmap::Block* minus, Fn&& fn) {
  for (std::size_t w = 0; w < VoxelBitmap::kWordsPerBlock; ++w) {
    std::uint64_t bits = block.words[w].load(std::memory_order_relaxed);
    if (minus != nullptr) bits &= ~minus->words[w].load(std::memory_order_relaxed);
    while (bits != 0) {
      const int b = std::countr_zero(bits);
      fn((w << 6) | static_cast<std::uint64_t>(b));
      bits &= bits - 1;
    }
  }
}

std::size_t popcount(const VoxelBitmap::Block& block, const VoxelBitmap::Block* minus) {
  std::size_t n = 0;
  for (std::size_t w = 0; w < VoxelBitmap::kWordsPerBlock; ++w) {
    std::uint64_t bits = block.words[w].load(std::memory_order_relaxed);
    if (minus != nullptr) bits &= ~minus->words[w].load(std::memory_order_relaxed);
    n += static_cast<std::size_t>(std::popcount(bits));
  }
  return n;
}

// Flattens a bitmap into sorted Morton codes, in parallel over blocks.
std::vector<std::uint64_t> extract(const VoxelBitmap& set, const VoxelBitmap* minus) {
  const auto blocks = set.sortedBlocks();
  std::vector<const VoxelBitmap::Block*> minus_blocks(blocks.size(), nullptr);
  std::vector<std::size_t> offset(blocks.size() + 1, 0);
  tbb::parallel_for(std::size_t{0}, blocks.size(), [&](std::size_t i) {
    if (minus != nullptr) minus_blocks[i] = minus->find(blocks[i].first);
    offset[i + 1] = popcount(*blocks[i].second, minus_blocks[i]);
  });
  for (std::size_t i = 0; i < blocks.size(); ++i) offset[i + 1] += offset[i];
  std::vector<std::uint64_t> codes(offset.back());
  tbb::parallel_for(std::size_t{0}, blocks.size(), [&](std::size_t i) {
    const std::uint64_t base = blocks[i].first << VoxelBitmap::kBlockCodeBits;
    std::size_t k = offset[i];
    forEachBit(*blocks[i].second, minus_blocks[i],
               [&](std::uint64_t local) { codes[k++] = base | local; });
  });
  return codes;
}

// The voxels a ray passes, into the free set; with a grazing guard, except those it
// meets at a grazing angle within the clearance of a surface plane (docs/occupancy.md,
// "Grazing rays"). Counts the spared voxels.
void insertFreeKeys(const octomap::KeyRay& keyray, const octomap::point3d& origin,
                    const octomap::point3d& end, const octomap::OcTree& tree,
                    const GrazingRule& grazing, GrazingGuard::Reader* guard,
                    VoxelBitmap::Writer& free_writer, Counters& c) {
  if (guard == nullptr) {
    for (const octomap::OcTreeKey& k : keyray) free_writer.insert(mortonFromKey(k));
    return;
  }
  const octomap::point3d ray = (end - origin).normalized();
  const Eigen::Vector3f dir(ray.x(), ray.y(), ray.z());
  for (const octomap::OcTreeKey& k : keyray) {
    const std::uint64_t code = mortonFromKey(k);
    if (const SurfacePlane* plane = guard->find(code);
        plane != nullptr && std::abs(dir.dot(plane->normal)) < grazing.max_cos) {
      const octomap::point3d v = tree.keyToCoord(k);
      const Eigen::Vector3f centre(v.x(), v.y(), v.z());
      if (std::abs(plane->normal.dot(centre - plane->centroid)) < grazing.clearance_m) {
        ++c.spared;
        continue;
      }
    }
    free_writer.insert(code);
  }
}

}  // namespace

ScanKeys ScanKeyComputer::compute(std::span<const Eigen::Vector3f> points,
                                  const Eigen::Vector3f& origin_f, double max_range_m,
                                  Progress& progress, const GrazingRule& grazing) {
  free_.clear();
  occupied_.clear();
  const octomap::point3d origin(origin_f.x(), origin_f.y(), origin_f.z());
  const double maxrange = max_range_m;
  tbb::enumerable_thread_specific<octomap::KeyRay> rays;
  tbb::enumerable_thread_specific<GrazingGuard::Reader> guards(
      [&] { return GrazingGuard::Reader(*grazing.guard); });
  tbb::combinable<Counters> counters;

  // OctoMap's KeyRay holds at most sizeMax() keys and overruns silently beyond (an
  // assert only); refuse such rays instead. A DDA ray visits |dk|_1 + 1 voxels at most.
  octomap::OcTreeKey origin_key;
  const bool origin_in_map = tree_.coordToKeyChecked(origin, origin_key);
  const long ray_limit = static_cast<long>(octomap::KeyRay().sizeMax()) - 2;

  auto trace = [&](const tbb::blocked_range<std::size_t>& r) {
    octomap::KeyRay& keyray = rays.local();
    Counters& c = counters.local();
    VoxelBitmap::Writer free_writer(free_);
    VoxelBitmap::Writer occ_writer(occupied_);
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Eigen::Vector3f& q = points[i];
      const octomap::point3d p(q.x(), q.y(), q.z());
      ++c.rays;
      // Exactly the no-bounding-box branch of OccupancyOcTreeBase::computeUpdate.
      const bool within = (maxrange < 0.0) || ((p - origin).norm() <= maxrange);
      const octomap::point3d end =
          within ? p : origin + (p - origin).normalized() * static_cast<float>(maxrange);
      if (!within) ++c.clipped;
      octomap::OcTreeKey end_key;
      if (origin_in_map && tree_.coordToKeyChecked(end, end_key)) {
        const long span = std::labs(long(end_key[0]) - long(origin_key[0])) +
                          std::labs(long(end_key[1]) - long(origin_key[1])) +
                          std::labs(long(end_key[2]) - long(origin_key[2]));
        if (span > ray_limit)
          throw UsageError("occupancy: a ray of " + std::to_string(span) +
                           " voxels exceeds OctoMap's KeyRay limit; set max_range_m");
        if (tree_.computeRayKeys(origin, end, keyray)) {
          c.voxels += keyray.size();
          insertFreeKeys(keyray, origin, end, tree_, grazing,
                         grazing.guard ? &guards.local() : nullptr, free_writer, c);
        }
      } else {
        ++c.out_of_map;  // computeRayKeys would refuse it (and print a warning)
      }
      if (within) {
        octomap::OcTreeKey key;
        if (tree_.coordToKeyChecked(p, key)) occ_writer.insert(mortonFromKey(key));
      }
    }
  };

  for (std::size_t begin = 0; begin < points.size(); begin += kPointsPerChunk) {
    progress.update(begin, points.size());
    const std::size_t end = std::min(points.size(), begin + kPointsPerChunk);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, kPointsPerTask), trace);
  }
  progress.update(points.size(), points.size());

  ScanKeys out;
  out.free_codes = extract(free_, &occupied_);
  out.occupied_codes = extract(occupied_, nullptr);
  counters.combine_each([&](const Counters& c) {
    out.rays += c.rays;
    out.clipped_rays += c.clipped;
    out.out_of_map += c.out_of_map;
    out.ray_voxels += c.voxels;
    out.spared_voxels += c.spared;
  });
  return out;
}

}  // namespace wl::occupancy_detail
