#pragma once
// Which sensor's evidence made a voxel of the combined grid occupied (the
// seed paper's Fig. 18: the band at the waterline where LiDAR and sonar meet). Decided
// at the union (grid_union.hpp), from the two grids as they were before it:
//   Sonar (1): the sonar grid holds occupied evidence (log-odds > 0) and the LiDAR grid
//              does not (unknown there, or net free);
//   Both (2):  both grids hold occupied evidence;
//   Lidar (0): every other voxel: the LiDAR grid alone holds occupied evidence, or neither
//              grid does (only a threshold below 0.5 exports such voxels).
// The decision does not depend on the occupied threshold, so it is made once by the
// occupancy stage and applied by every export (occupancy.ply's vertex property `source`).
// Only the voxels that are not Lidar are stored: the sonar's occupied voxels are few.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <unordered_map>

namespace octomap {
class OcTree;
}

namespace wl {

struct OccupiedVoxels;

enum class VoxelSource : std::uint8_t { Lidar = 0, Sonar = 1, Both = 2 };

// Key: packOcTreeKey (octree_key.hpp); value: VoxelSource, never Lidar.
using VoxelSources = std::unordered_map<std::uint64_t, std::uint8_t>;

// Call before merging `sonar` into `lidar`. Pruned cubes of the sonar grid with occupied
// evidence count voxel by voxel. Throws UsageError when the resolutions differ.
VoxelSources unionVoxelSources(const octomap::OcTree& lidar, const octomap::OcTree& sonar);

// voxels.centres.source set for every centre (keys from `tree`, the grid the centres came
// from): the stored source, else Lidar.
void labelVoxelSources(OccupiedVoxels& voxels, const octomap::OcTree& tree,
                       const VoxelSources& sources);

// sonar_voxels and both_voxels of a VoxelSources (report.json, occupancy stage).
nlohmann::json toJson(const VoxelSources& s);

// voxel_sources.bin: the 8 bytes "WLVSRC1\n", the record count (uint64), then per record
// the packed key (uint64) and the source (uint8); little-endian hosts only. Atomic.
void writeVoxelSources(const std::filesystem::path& file, const VoxelSources& sources);
// InputError (file, offset, record) when the file is not one, is truncated or holds a
// source other than 1 or 2.
VoxelSources readVoxelSources(const std::filesystem::path& file);

}  // namespace wl
