#include "core/occupancy/grid_union.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace wl {

namespace {

using Node = octomap::OcTreeNode;

class Merger {
 public:
  Merger(octomap::OcTree& target, UnionRule rule)
      : t_(target),
        rule_(rule),
        clamp_min_(target.getClampingThresMinLog()),
        clamp_max_(target.getClampingThresMaxLog()) {}

  // a exists in the target (a_unknown: just created, holds no evidence yet); b in other.
  void merge(Node* a, bool a_unknown, const octomap::OcTree& other, const Node* b) {
    if (!other.nodeHasChildren(b)) {
      assign(a, a_unknown, b->getLogOdds());
      return;
    }
    if (!a_unknown && !t_.nodeHasChildren(a)) t_.expandNode(a);  // pruned: children copy it
    for (unsigned c = 0; c < 8; ++c) {
      if (!other.nodeChildExists(b, c)) continue;
      bool created = false;
      if (!t_.nodeChildExists(a, c)) {
        t_.createNodeChild(a, c);
        created = true;
      }
      merge(t_.getNodeChild(a, c), created, other, other.getNodeChild(b, c));
    }
    finish(a);
  }

  float combine(float la, float lb) const {
    const float v = rule_ == UnionRule::SumLogOdds ? la + lb : std::max(la, lb);
    return std::clamp(v, clamp_min_, clamp_max_);
  }

  // The whole cube of `a` receives the other grid's uniform value lb.
  void assign(Node* a, bool a_unknown, float lb) {
    if (a_unknown) {
      a->setLogOdds(std::clamp(lb, clamp_min_, clamp_max_));
      return;
    }
    if (!t_.nodeHasChildren(a)) {
      a->setLogOdds(combine(a->getLogOdds(), lb));
      return;
    }
    for (unsigned c = 0; c < 8; ++c) {
      if (t_.nodeChildExists(a, c)) {
        assign(t_.getNodeChild(a, c), false, lb);
      } else {  // unknown octant of a: takes b's value as a whole (a pruned cube)
        t_.createNodeChild(a, c);
        assign(t_.getNodeChild(a, c), true, lb);
      }
    }
    finish(a);
  }

  // Clamps every leaf to the target's thresholds and re-prunes (for a swapped-in tree).
  void clampAll(Node* a) {
    if (!t_.nodeHasChildren(a)) {
      a->setLogOdds(std::clamp(a->getLogOdds(), clamp_min_, clamp_max_));
      return;
    }
    for (unsigned c = 0; c < 8; ++c)
      if (t_.nodeChildExists(a, c)) clampAll(t_.getNodeChild(a, c));
    finish(a);
  }

 private:
  void finish(Node* a) {
    if (!t_.pruneNode(a)) a->updateOccupancyChildren();
  }

  octomap::OcTree& t_;
  UnionRule rule_;
  float clamp_min_;
  float clamp_max_;
};

}  // namespace

UnionStats mergeOccupancyInto(octomap::OcTree& target, const octomap::OcTree& other,
                              UnionRule rule) {
  if (std::abs(target.getResolution() - other.getResolution()) > 1e-12)
    throw UsageError("occupancy union: resolutions differ (" +
                     std::to_string(target.getResolution()) + " m and " +
                     std::to_string(other.getResolution()) + " m)");
  if (&target == &other) throw UsageError("occupancy union: a grid cannot be merged into itself");
  UnionStats stats;
  stats.nodes_before = target.size();
  const Node* b_root = other.getRoot();
  if (b_root != nullptr) {
    if (target.getRoot() == nullptr) {
      // Nothing known in the target: the union is `other` (root is protected, so its
      // content is swapped in), clamped to the target's thresholds.
      octomap::OcTree copy(other);
      target.swapContent(copy);
      Merger(target, rule).clampAll(target.getRoot());
    } else {
      Merger(target, rule).merge(target.getRoot(), false, other, b_root);
    }
  }
  stats.nodes_after = target.size();
  return stats;
}

std::unique_ptr<octomap::OcTree> occupancyUnion(const octomap::OcTree& a, const octomap::OcTree& b,
                                                UnionRule rule) {
  auto out = std::make_unique<octomap::OcTree>(a);
  mergeOccupancyInto(*out, b, rule);
  return out;
}

}  // namespace wl
