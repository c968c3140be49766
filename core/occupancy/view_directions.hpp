#pragma once
// Per voxel that a ray ended in (a hit), the sum of the unit vectors from each hit point
// toward the origin of the scan that saw it: the mesh stage orients each surface voxel's
// normal toward the sensors that saw it, and leaves out occupied voxels no ray ended in.
// Kept beside the fused tree as view_dirs.bin (format below).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <span>
#include <unordered_map>

#include "core/common/progress.hpp"

namespace octomap {
class OcTree;
}

namespace wl {

// Key: packOcTreeKey (octree_key.hpp) of the voxel's OctoMap key.
using ViewDirections = std::unordered_map<std::uint64_t, Eigen::Vector3f>;

// Adds the unit vectors hit -> origin of one scan's end points to dirs. Which end points
// are hits is decided exactly as OctoMap's OccupancyOcTreeBase::computeUpdate does (float
// point3d, norm <= max range; max_range_m 0: no limit), so every voxel a hit made
// occupied has a direction. tree gives the keys (its resolution and centre).
void addViewDirections(const octomap::OcTree& tree, std::span<const Eigen::Vector3f> points,
                       const Eigen::Vector3d& origin_m, double max_range_m, ViewDirections& dirs);

// view_dirs.bin: the 8 bytes "WLVDIR1\n", the record count (uint64), then per record the
// packed key (uint64) and the summed direction (3 float32); little-endian hosts only.
// Written atomically.
void writeViewDirections(const std::filesystem::path& file, const ViewDirections& dirs);
// InputError (file, offset, record) when the file is not one or is truncated;
// CancelledError when progress is cancelled (checked while reading).
ViewDirections readViewDirections(const std::filesystem::path& file,
                                  const Progress& progress = Progress::null());

}  // namespace wl
