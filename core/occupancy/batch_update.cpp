#include "core/occupancy/batch_update.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>

#include "core/occupancy/morton.hpp"

namespace wl::occupancy_detail {

namespace {

using Node = octomap::OcTreeNode;

// Subtrees with more keys than this are split across threads.
constexpr std::size_t kParallelKeys = 1 << 14;

// Access to the node counter of an OcTree (protected in OcTreeBaseImpl). Forming the
// member pointer through a derived class is the standard way to reach it.
struct TreeCounters : octomap::OcTree {
  static std::size_t& size(octomap::OcTree& t) { return t.*(&TreeCounters::tree_size); }
  static bool& sizeChanged(octomap::OcTree& t) { return t.*(&TreeCounters::size_changed); }
};

// OcTreeBaseImpl's node operations (createNodeChild, expandNode, pruneNode) allocate and
// free nodes of whatever tree the node belongs to, but count them in `this->tree_size`.
// Each thread calls them on its own empty "counter" tree so that no counter is shared;
// the main tree's count is corrected once at the end.
struct Worker {
  explicit Worker(double resolution) : counter(std::make_unique<octomap::OcTree>(resolution)) {}
  std::unique_ptr<octomap::OcTree> counter;
};

class Updater {
 public:
  Updater(octomap::OcTree& tree, float delta)
      : tree_(tree),
        delta_(delta),
        clamp_min_(tree.getClampingThresMinLog()),
        clamp_max_(tree.getClampingThresMaxLog()),
        depth_(tree.getTreeDepth()),
        workers_([&tree] { return Worker(tree.getResolution()); }) {}

  void run(Node* root, bool root_created, const std::uint64_t* b, const std::uint64_t* e) {
    apply(root, root_created, 0, b, e);
    std::size_t delta_nodes = 0;  // modular sum; the true change may be negative
    for (Worker& w : workers_) {
      delta_nodes += w.counter->size();
      TreeCounters::size(*w.counter) = 0;
    }
    TreeCounters::size(tree_) += delta_nodes;
    TreeCounters::sizeChanged(tree_) = true;
  }

 private:
  // updateNode's early abort: "no change: node already at threshold".
  bool atClamp(const Node* n) const {
    const float v = n->getLogOdds();
    return (delta_ >= 0 && v >= clamp_max_) || (delta_ <= 0 && v <= clamp_min_);
  }

  void apply(Node* node, bool just_created, unsigned depth, const std::uint64_t* b,
             const std::uint64_t* e) {
    if (depth == depth_) {  // a voxel; b..e holds its one key
      if (!just_created && atClamp(node)) return;
      tree_.updateNodeLogOdds(node, delta_);
      return;
    }
    octomap::OcTree& counter = *workers_.local().counter;
    if (!just_created && !tree_.nodeHasChildren(node)) {
      // A pruned node: search() returns it, so every key below it aborts early when it
      // is clamped; otherwise updateNodeRecurs expands it (children copy its value).
      if (atClamp(node)) return;
      counter.expandNode(node);
    }
    // Split b..e by the child index at this depth (codes are sorted).
    std::array<const std::uint64_t*, 9> cut{};
    cut[0] = b;
    for (unsigned c = 0; c < 8; ++c) {
      cut[c + 1] = std::partition_point(
          cut[c], e, [&](std::uint64_t m) { return childDigit(m, depth, depth_) <= c; });
    }
    std::array<bool, 8> created{};
    for (unsigned c = 0; c < 8; ++c) {
      if (cut[c] == cut[c + 1]) continue;
      if (!tree_.nodeChildExists(node, c)) {
        counter.createNodeChild(node, c);
        created[c] = true;
      }
    }
    auto child = [&](unsigned c) {
      if (cut[c] != cut[c + 1])
        apply(tree_.getNodeChild(node, c), created[c], depth + 1, cut[c], cut[c + 1]);
    };
    if (static_cast<std::size_t>(e - b) > kParallelKeys) {
      tbb::parallel_for(0u, 8u, child);
    } else {
      for (unsigned c = 0; c < 8; ++c) child(c);
    }
    // "prune node if possible, otherwise set own probability"
    if (!workers_.local().counter->pruneNode(node)) node->updateOccupancyChildren();
  }

  octomap::OcTree& tree_;
  const float delta_;
  const float clamp_min_;
  const float clamp_max_;
  const unsigned depth_;
  tbb::enumerable_thread_specific<Worker> workers_;
};

}  // namespace

void applyUpdates(octomap::OcTree& tree, std::span<const std::uint64_t> codes,
                  float log_odds_delta) {
  if (codes.empty()) return;
  const std::uint64_t* b = codes.data();
  const std::uint64_t* e = b + codes.size();
  if (tree.getRoot() == nullptr) {
    // The root is created by the public API (OcTreeBaseImpl::root is protected): the
    // first key goes through updateNode itself; the order of keys does not matter.
    tree.updateNode(keyFromMorton(*b), log_odds_delta, false);
    ++b;
    if (b == e) return;
  }
  Updater(tree, log_odds_delta).run(tree.getRoot(), false, b, e);
}

}  // namespace wl::occupancy_detail
