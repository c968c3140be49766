#pragma once
// The voxels one scan updates, computed in parallel: the same free and occupied key
// sets as OccupancyOcTreeBase::computeUpdate(scan, origin, free, occupied, maxrange) of
// OctoMap 1.9.7 (no bounding box limit), which is the expensive part of insertPointCloud.
// Per point p (float, like octomap::point3d):
//   |p - origin| <= max_range (or max_range < 0): free  += computeRayKeys(origin, p),
//                                                  occupied += key(p) when in the map;
//   otherwise: free += computeRayKeys(origin, origin + dir * max_range).
// Then free -= occupied ("prefer occupied cells over free ones"). Rays are traced with
// the tree's own computeRayKeys (const, one KeyRay per thread), so every key is OctoMap's.
// With the grazing rule (surface_planes.hpp) a ray does not free a voxel whose centre
// lies within clearance_m of its cell's surface plane when the ray meets that plane at a
// grazing angle (|direction . normal| < max_cos): such a pass is no evidence that the
// surface is not there. Without planes, the sets are OctoMap's exactly.
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/progress.hpp"
#include "core/occupancy/voxel_bitmap.hpp"

namespace wl::occupancy_detail {

struct ScanKeys {
  std::vector<std::uint64_t> free_codes;      // Morton codes (morton.hpp), ascending, unique
  std::vector<std::uint64_t> occupied_codes;  // ascending, unique, disjoint from free_codes
  std::uint64_t rays = 0;                     // points traced
  std::uint64_t clipped_rays = 0;             // longer than max_range: cut, no endpoint
  std::uint64_t out_of_map = 0;               // outside the 16-bit key range: skipped
  std::uint64_t ray_voxels = 0;               // voxels visited by all rays (with repeats)
  std::uint64_t spared_voxels = 0;            // free updates withheld by the grazing rule
};

class GrazingGuard;

struct GrazingRule {
  const GrazingGuard* guard = nullptr;  // none: OctoMap's update
  double clearance_m = 0;
  double max_cos = 0;
};

class ScanKeyComputer {
 public:
  explicit ScanKeyComputer(const octomap::OcTree& tree) : tree_(tree) {}

  // progress.update() is called from the calling thread between chunks of points.
  ScanKeys compute(std::span<const Eigen::Vector3f> points, const Eigen::Vector3f& origin,
                   double max_range_m, Progress& progress, const GrazingRule& grazing = {});

 private:
  const octomap::OcTree& tree_;
  VoxelBitmap free_;
  VoxelBitmap occupied_;
};

}  // namespace wl::occupancy_detail
