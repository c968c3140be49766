#pragma once
// A concurrent set of voxels for one scan: a sparse map of 32^3-voxel blocks, each a
// 4 KiB bitmap indexed by the voxel's Morton code (morton.hpp), so that a block is
// exactly one octree node at depth 11 and bits come out in the octree's DFS order.
// Many threads insert at once (atomic bit-or, no locks on the hot path); reading is done
// after all writers have finished. Replaces the per-scan octomap::KeySet (an
// unordered_set) of OccupancyOcTreeBase::computeUpdate.
#include <tbb/concurrent_unordered_map.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace wl::occupancy_detail {

class VoxelBitmap {
 public:
  static constexpr unsigned kBlockCodeBits = 15;  // 32^3 voxels per block
  static constexpr std::size_t kWordsPerBlock = (std::size_t{1} << kBlockCodeBits) / 64;

  struct Block {
    std::atomic<std::uint64_t> words[kWordsPerBlock];  // value-initialised (C++20)
  };

  VoxelBitmap() = default;
  VoxelBitmap(const VoxelBitmap&) = delete;
  VoxelBitmap& operator=(const VoxelBitmap&) = delete;
  ~VoxelBitmap();

  // One writer per thread: caches the last block, since consecutive voxels of a ray
  // almost always share it.
  class Writer {
   public:
    explicit Writer(VoxelBitmap& map) : map_(&map) {}
    void insert(std::uint64_t code) {
      const std::uint64_t id = code >> kBlockCodeBits;
      if (id != cached_id_ || cached_ == nullptr) {
        cached_ = map_->blockFor(id);
        cached_id_ = id;
      }
      std::atomic<std::uint64_t>& w =
          cached_->words[(code & ((std::uint64_t{1} << kBlockCodeBits) - 1)) >> 6];
      const std::uint64_t bit = std::uint64_t{1} << (code & 63u);
      if ((w.load(std::memory_order_relaxed) & bit) == 0)
        w.fetch_or(bit, std::memory_order_relaxed);
    }

   private:
    VoxelBitmap* map_;
    std::uint64_t cached_id_ = 0;
    Block* cached_ = nullptr;
  };

  // Finds or creates the block with this id (code >> kBlockCodeBits). Thread-safe.
  Block* blockFor(std::uint64_t id);
  // Nullptr when absent. Not to be called while writers run.
  const Block* find(std::uint64_t id) const;
  // (id, block) for every block, ids ascending. Not to be called while writers run.
  std::vector<std::pair<std::uint64_t, const Block*>> sortedBlocks() const;
  std::size_t blockCount() const { return map_.size(); }
  // Removes every voxel; blocks are kept for reuse by the next scan.
  void clear();

 private:
  tbb::concurrent_unordered_map<std::uint64_t, Block*> map_;
  std::mutex pool_mutex_;
  std::vector<std::unique_ptr<Block>> owned_;  // every block ever allocated
  std::vector<Block*> spare_;                  // zeroed blocks available for reuse
};

}  // namespace wl::occupancy_detail
