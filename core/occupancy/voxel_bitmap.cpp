#include "core/occupancy/voxel_bitmap.hpp"

#include <algorithm>
#include <cstring>

namespace wl::occupancy_detail {

VoxelBitmap::~VoxelBitmap() = default;

VoxelBitmap::Block* VoxelBitmap::blockFor(std::uint64_t id) {
  if (auto it = map_.find(id); it != map_.end()) return it->second;
  Block* fresh = nullptr;
  {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    if (!spare_.empty()) {
      fresh = spare_.back();
      spare_.pop_back();
    } else {
      owned_.push_back(std::make_unique<Block>());
      fresh = owned_.back().get();
    }
  }
  auto [it, inserted] = map_.insert({id, fresh});
  if (!inserted) {  // another thread created it first: give ours back (still zero)
    std::lock_guard<std::mutex> lock(pool_mutex_);
    spare_.push_back(fresh);
  }
  return it->second;
}

const VoxelBitmap::Block* VoxelBitmap::find(std::uint64_t id) const {
  auto it = map_.find(id);
  return it == map_.end() ? nullptr : it->second;
}

std::vector<std::pair<std::uint64_t, const VoxelBitmap::Block*>> VoxelBitmap::sortedBlocks() const {
  std::vector<std::pair<std::uint64_t, const Block*>> out;
  out.reserve(map_.size());
  for (const auto& [id, block] : map_) out.emplace_back(id, block);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

void VoxelBitmap::clear() {
  for (auto& [id, block] : map_) {
    for (auto& w : block->words) w.store(0, std::memory_order_relaxed);
    spare_.push_back(block);
  }
  map_.clear();
}

}  // namespace wl::occupancy_detail
