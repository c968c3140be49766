#pragma once
// What leaves the occupancy stage: occupied voxel centres with their probability (for
// the mesher, the GUI and occupancy.ply) and the OctoMap binary tree (occupancy.bt).
// The occupied-probability threshold is applied here, on the fused tree, so changing it
// never re-runs fusion (docs/architecture.md, "Data flow").
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/geometry/point_cloud.hpp"

namespace octomap {
class OcTree;
}

namespace wl {

class MappedFile;

struct OccupiedVoxels {
  // Voxel centres, metres, map frame (DFS order of the tree); centres.source, when set, is
  // the VoxelSource of each (voxel_sources.hpp: 0 LiDAR, 1 sonar, 2 both).
  PointCloud centres;
  std::vector<float> probability;  // P(occupied) per centre, in [clamp_min, clamp_max]
  double voxel_size_m = 0;
};

// Every voxel with P(occupied) >= threshold (OctoMap's isNodeOccupied uses >= on the
// log-odds). Pruned leaves (uniform 2^k-voxel cubes) are expanded into their voxels.
// threshold in (0, 1); throws UsageError otherwise.
OccupiedVoxels occupiedCentres(const octomap::OcTree& tree, double threshold);
// occupied_voxels, occupied_volume_m3 and the probabilities' min, mean and max (0 for none);
// with sources, source_lidar_voxels, source_sonar_voxels and source_both_voxels.
nlohmann::json toJson(const OccupiedVoxels& v);

// occupancy.ply: binary little-endian PLY, vertex x y z (float), source (uchar, when the
// centres have sources), probability (float). Atomic.
void writeOccupancyPly(const std::filesystem::path& file, const OccupiedVoxels& voxels);

// Reads occupancy.ply back (docs/contract.md: occupied voxel centres with vertex property
// `probability`, and `source` when present: then centres.source), in any of PLY's three
// encodings; voxel_size_m is 0 (the file does not hold it). Throws InputError (file, byte offset or
// record, what is wrong) when the file is not a PLY, lacks x / y / z / probability, is truncated,
// or holds a probability outside [0, 1], a source above 2 or a non-finite coordinate.
OccupiedVoxels readOccupancyPly(const std::filesystem::path& file);
OccupiedVoxels readOccupancyPly(const MappedFile& bytes);  // a file or bytes in memory

// occupancy.bt: OctoMap's binary format (octovis, octomap tools), which stores the
// maximum-likelihood state of every node: occupied means P >= threshold. The tree's own
// occupancy threshold is set to `threshold` for the write and restored afterwards, so do
// not call this while another thread reads the tree. Atomic (temporary file + rename).
void writeOccupancyBt(const std::filesystem::path& file, octomap::OcTree& tree, double threshold);

}  // namespace wl
