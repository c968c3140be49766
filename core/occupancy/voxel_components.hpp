#pragma once
// Connected components of a set of voxels, two voxels being neighbours when their keys
// differ by at most `reach` on every axis (reach 1: 26-connectivity, face, edge or corner
// neighbours), for removing small isolated clusters of occupied voxels before meshing:
// sparse spurious returns (foam and glints on the water, a bird) each occupy a voxel or
// two metres from any other, while the structure's voxels form large sets, even where a
// surface seen at grazing angles is occupied only every second or third voxel (reach 2
// or 3 bridges those gaps). Union-find over a hash of the keys; each voxel looks up the
// ((2 reach + 1)^3 - 1) / 2 neighbours "after" it, so each pair is looked at once.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/common/progress.hpp"
#include "core/occupancy/octree_key.hpp"

namespace wl {

// Keys: OctoMap voxel keys packed by packOcTreeKey (octree_key.hpp).

struct VoxelComponents {
  std::vector<std::uint32_t> label;           // per input voxel, 0 .. size.size()-1
  std::vector<std::uint32_t> component_size;  // voxels per component
};

// Duplicate keys are allowed (they join the same component and count once each).
// reach >= 1 (UsageError otherwise). progress: checked for cancellation every few
// thousand voxels (CancelledError); nothing is reported.
VoxelComponents voxelComponents(const std::vector<std::uint64_t>& keys, int reach = 1,
                                const Progress& progress = Progress::null());

// keep[i] = voxel i lies in a component of at least min_voxels voxels (min_voxels <= 1:
// every voxel is kept). Returns the number of voxels dropped.
std::size_t keepLargeComponents(const std::vector<std::uint64_t>& keys, std::size_t min_voxels,
                                int reach, std::vector<char>& keep,
                                const Progress& progress = Progress::null());

}  // namespace wl
