#pragma once
// Applies one sensor-model update (a log-odds delta: the miss or the hit value) to a set
// of voxels, with exactly the tree OctoMap leaves after calling
//   tree.updateNode(key, delta, /*lazy_eval=*/false)
// once for every key (OccupancyOcTreeBase::updateNode / updateNodeRecurs, 1.9.7):
// the same early abort at clamped leaves, expansion of pruned nodes, creation of
// missing children, leaf update with clamping, and pruning or max-of-children update of
// every inner node on the way back up.
//
// Why a batch gives the same tree: each key is updated once, with the same delta, so
// leaf values do not depend on the order; and every inner node on an updated path is
// re-pruned or re-evaluated after its last child changed, so the shape only depends on
// the final leaf values. The keys arrive in DFS order (sorted Morton codes), each path
// is walked once, and disjoint subtrees are updated on different threads.
#include <octomap/OcTree.h>

#include <cstdint>
#include <span>

namespace wl::occupancy_detail {

// codes: Morton codes (morton.hpp), ascending and unique. Not thread-safe with respect to
// other users of `tree`. The tree must not use change detection or a bounding box.
void applyUpdates(octomap::OcTree& tree, std::span<const std::uint64_t> codes,
                  float log_odds_delta);

}  // namespace wl::occupancy_detail
