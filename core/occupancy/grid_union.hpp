#pragma once
// Union of two occupancy grids of the same resolution: seed paper Algorithm 3 line 13,
// "SonarAndVelodyneGrid = OccupancyGrid ∪ OccupancyGridSonar".
//
// Semantics, per voxel (log-odds l, "unknown" = not in the tree):
//   known in one grid only         -> that grid's value (the other sensor saw nothing);
//   known in both, SumLogOdds      -> clamp(l_a + l_b): Bayesian fusion of independent
//                                     evidence, as if the other sensor's measurements had
//                                     been inserted into this grid (OctoMap's update rule);
//   known in both, MaxLogOdds      -> max(l_a, l_b): the more confident "occupied" wins,
//                                     so sonar never thins the LiDAR structure and back.
// Clamping uses the target's thresholds. The result is pruned like an OctoMap update
// leaves it (every collapsible node collapsed, inner nodes = max of children).
#include <cstdint>
#include <memory>

namespace octomap {
class OcTree;
}

namespace wl {

enum class UnionRule { SumLogOdds, MaxLogOdds };

struct UnionStats {
  std::uint64_t nodes_before = 0;
  std::uint64_t nodes_after = 0;
};

// Merges `other` into `target`. Throws UsageError when the resolutions differ.
UnionStats mergeOccupancyInto(octomap::OcTree& target, const octomap::OcTree& other,
                              UnionRule rule = UnionRule::SumLogOdds);

// A new tree: a copy of `a` with `b` merged in (a's sensor-model parameters).
std::unique_ptr<octomap::OcTree> occupancyUnion(const octomap::OcTree& a, const octomap::OcTree& b,
                                                UnionRule rule = UnionRule::SumLogOdds);

}  // namespace wl
