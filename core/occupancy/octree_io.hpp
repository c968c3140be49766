#pragma once
// The fused tree on disk (OctoMap's .ot format: every node's log-odds, so any occupancy
// threshold can be applied later) and its leaf and voxel counts.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/common/progress.hpp"

namespace octomap {
class OcTree;
}

namespace wl {

// Writes tree as OctoMap's .ot (AbstractOcTree::write), atomically. Error on failure.
void writeOcTreeFile(const std::filesystem::path& file, const octomap::OcTree& tree);
// Reads a .ot file written by writeOcTreeFile. The header is parsed here and the nodes by
// the tree's own readData() (AbstractOcTree::read would do the same but print to stderr).
// InputError naming the file when it is not an OcTree .ot or is truncated.
std::unique_ptr<octomap::OcTree> readOcTreeFile(const std::filesystem::path& file);

// Leaves, and the voxels they cover (a pruned leaf at depth d covers 8^(16-d) voxels).
struct OcTreeCounts {
  std::uint64_t leaves = 0, known_voxels = 0, occupied_voxels = 0;
};
// Counts at the tree's own occupancy threshold; progress checked for cancellation.
OcTreeCounts countOcTree(const octomap::OcTree& tree, const Progress& progress = Progress::null());
// leaf_nodes, known_voxels, occupied_voxels_at_0_5 (the tree's own threshold, 0.5 by
// default), and known_volume_m3 for voxels of voxel_m.
nlohmann::json toJson(const OcTreeCounts& c, double voxel_m);

}  // namespace wl
