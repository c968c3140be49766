#pragma once
// Leaf-by-leaf comparison of two OctoMap trees, both ways.
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <tuple>

namespace wl::test {

struct TreeDiff {
  std::uint64_t leaves_a = 0, leaves_b = 0;
  std::uint64_t missing_in_b = 0, missing_in_a = 0;  // leaf (key, depth) absent or not a leaf
  double max_log_odds_diff = 0;                      // over leaves present in both
  std::string first_problem;
};

inline void diffOneWay(const octomap::OcTree& a, const octomap::OcTree& b, std::uint64_t& leaves,
                       std::uint64_t& missing, double& max_diff, std::string& problem) {
  for (auto it = a.begin_leafs(), end = a.end_leafs(); it != end; ++it) {
    ++leaves;
    const octomap::OcTreeNode* n = b.search(it.getKey(), it.getDepth());
    // search() stops at the deepest existing node; the same leaf must exist at the same
    // depth and have no children.
    bool same = n != nullptr && !b.nodeHasChildren(n);
    if (same) {
      // Check the depth: the node found must not be a coarser pruned ancestor.
      unsigned depth = 0;
      const octomap::OcTreeNode* cur = b.getRoot();
      const octomap::OcTreeKey k = it.getKey();
      while (cur != nullptr && cur != n && depth < b.getTreeDepth()) {
        unsigned pos = 0;
        const unsigned bit = b.getTreeDepth() - 1 - depth;
        if (k[0] & (1u << bit)) pos |= 1;
        if (k[1] & (1u << bit)) pos |= 2;
        if (k[2] & (1u << bit)) pos |= 4;
        cur = b.nodeChildExists(cur, pos) ? b.getNodeChild(cur, pos) : nullptr;
        ++depth;
      }
      same = (cur == n && depth == it.getDepth());
    }
    if (!same) {
      ++missing;
      if (problem.empty())
        problem = "leaf at depth " + std::to_string(it.getDepth()) + " key (" +
                  std::to_string(it.getKey()[0]) + "," + std::to_string(it.getKey()[1]) + "," +
                  std::to_string(it.getKey()[2]) + ") has no twin";
      continue;
    }
    max_diff = std::max(max_diff, double(std::abs(n->getLogOdds() - it->getLogOdds())));
  }
}

inline TreeDiff diffTrees(const octomap::OcTree& a, const octomap::OcTree& b) {
  TreeDiff d;
  diffOneWay(a, b, d.leaves_a, d.missing_in_b, d.max_log_odds_diff, d.first_problem);
  diffOneWay(b, a, d.leaves_b, d.missing_in_a, d.max_log_odds_diff, d.first_problem);
  return d;
}

// Occupied voxels (pruned leaves expanded) as (x, y, z) keys.
inline std::set<std::tuple<int, int, int>> occupiedVoxelKeys(const octomap::OcTree& t) {
  std::set<std::tuple<int, int, int>> out;
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) {
    if (!t.isNodeOccupied(*it)) continue;
    const unsigned n = 1u << (t.getTreeDepth() - it.getDepth());
    const double half = 0.5 * it.getSize() - 0.5 * t.getResolution();
    const octomap::point3d c = it.getCoordinate();
    const octomap::OcTreeKey k0 = t.coordToKey(c.x() - half, c.y() - half, c.z() - half);
    for (unsigned z = 0; z < n; ++z)
      for (unsigned y = 0; y < n; ++y)
        for (unsigned x = 0; x < n; ++x) out.emplace(k0[0] + x, k0[1] + y, k0[2] + z);
  }
  return out;
}

}  // namespace wl::test
