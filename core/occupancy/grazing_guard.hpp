#pragma once
// The voxels the grazing rule protects (docs/occupancy.md "Grazing rays"): every voxel of
// the tree that holds a dense-cloud hit and lies on a fitted surface plane
// (surface_planes.hpp), with that plane. Only a voxel with a hit can become occupied, so
// these are all the rule needs; a ray meeting the plane of one of them at a grazing angle
// does not free it (scan_keys.hpp). Built in a first pass over the scans, then read by
// every ray: membership is one bit of a block bitmap (the block cached along the ray), the
// plane a hash lookup for the few voxels that are members.
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/occupancy/surface_planes.hpp"
#include "core/occupancy/voxel_bitmap.hpp"

namespace wl::occupancy_detail {

class GrazingGuard {
 public:
  GrazingGuard(const octomap::OcTree& tree, const SurfacePlaneField::Params& planes);

  // Every scan of the dense cloud (map frame), then finish().
  void add(std::span<const Eigen::Vector3f> points);
  void finish();

  std::size_t guardedVoxels() const { return planes_.size(); }
  // plane_cells_fine, plane_cells_coarse and guarded_voxels (the occupancy stage's summary).
  nlohmann::json summary() const;
  const SurfacePlaneField& field() const { return field_; }

  // One reader per thread: caches the last bitmap block.
  class Reader {
   public:
    explicit Reader(const GrazingGuard& g) : g_(&g) {}
    // The plane protecting voxel `code` (Morton, morton.hpp), or nullptr.
    const SurfacePlane* find(std::uint64_t code) {
      const std::uint64_t id = code >> VoxelBitmap::kBlockCodeBits;
      if (!valid_ || id != id_) {
        block_ = g_->bits_.find(id);
        id_ = id;
        valid_ = true;
      }
      if (block_ == nullptr) return nullptr;
      const std::uint64_t word =
          block_->words[(code & ((std::uint64_t{1} << VoxelBitmap::kBlockCodeBits) - 1)) >> 6].load(
              std::memory_order_relaxed);
      if (((word >> (code & 63u)) & 1u) == 0) return nullptr;
      const auto it = g_->planes_.find(code);
      return it == g_->planes_.end() ? nullptr : &it->second;
    }

   private:
    const GrazingGuard* g_;
    std::uint64_t id_ = 0;
    const VoxelBitmap::Block* block_ = nullptr;
    bool valid_ = false;
  };

 private:
  const octomap::OcTree& tree_;
  SurfacePlaneField field_;
  std::vector<std::uint64_t> hit_codes_;
  VoxelBitmap bits_;
  std::unordered_map<std::uint64_t, SurfacePlane> planes_;
};

}  // namespace wl::occupancy_detail
