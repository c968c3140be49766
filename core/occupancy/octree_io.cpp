#include "core/occupancy/octree_io.hpp"

#include <octomap/OcTree.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"

namespace wl {

void writeOcTreeFile(const std::filesystem::path& file, const octomap::OcTree& tree) {
  AtomicFile f(file);
  if (!tree.write(f.stream())) {
    f.throwIfWriteFailed();  // the reason when the disk refused
    throw Error("occupancy: OctoMap could not write " + file.string());
  }
  f.commit();
}

std::unique_ptr<octomap::OcTree> readOcTreeFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open");
  std::string line, id;
  double res = 0;
  std::getline(in, line);
  if (line.rfind("# Octomap OcTree file", 0) != 0)
    throw InputError(file, "not an OctoMap .ot file (first line '" + line + "')", 0);
  for (std::uint64_t n = 1; std::getline(in, line) && line != "data"; ++n) {
    std::istringstream ls(line);
    std::string token;
    ls >> token;
    if (token == "id")
      ls >> id;
    else if (token == "res")
      ls >> res;
    if (n > 100) throw InputError(file, "no 'data' line in the header", std::nullopt, n);
  }
  if (!in || id != "OcTree" || !(res > 0))
    throw InputError(file, "bad header (id '" + id + "', res " + std::to_string(res) + ")");
  auto tree = std::make_unique<octomap::OcTree>(res);
  const std::streamoff data_at = in.tellg();
  if (!tree->readData(in)) throw InputError(file, "truncated tree data", std::uint64_t(data_at));
  return tree;
}

OcTreeCounts countOcTree(const octomap::OcTree& tree, const Progress& progress) {
  OcTreeCounts c;
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const std::uint64_t n = std::uint64_t{1} << (3 * (depth - it.getDepth()));
    ++c.leaves;
    c.known_voxels += n;
    if (tree.isNodeOccupied(*it)) c.occupied_voxels += n;
    if ((c.leaves & 0xFFFFF) == 0) progress.checkCancelled();
  }
  return c;
}

nlohmann::json toJson(const OcTreeCounts& c, double voxel_m) {
  const double voxel_m3 = voxel_m * voxel_m * voxel_m;
  return {{"leaf_nodes", c.leaves},
          {"known_voxels", c.known_voxels},
          {"known_volume_m3", double(c.known_voxels) * voxel_m3},
          {"occupied_voxels_at_0_5", c.occupied_voxels}};
}

}  // namespace wl
