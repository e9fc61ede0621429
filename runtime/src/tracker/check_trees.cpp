// The tree table and the nodes. Trees lie back to back; each tree's nodes are the tree in
// preorder (a split's left subtree starts right after it and ends where its right subtree,
// `next`, starts), so every node is reached from the root exactly once and every walk ends
// at a leaf after fewer steps than the tree has nodes. The walk here keeps the right
// subtrees still to visit on a stack of kMaxTreeDepth entries (no recursion), which bounds
// every root-to-leaf path by max_tree_depth as it goes.
#include "tracker/tracker_opening.h"

namespace puppet::rt::tracker {
namespace {

// A subtree still to visit: nodes [begin, end) of the tree, its root at `depth` (the root of
// the tree is at depth 1).
struct Subtree {
  uint32_t begin, end, depth;
};

bool probe_in_range(const int16_t o[2]) {
  return o[0] >= -kMaxProbeMm && o[0] <= kMaxProbeMm && o[1] >= -kMaxProbeMm && o[1] <= kMaxProbeMm;
}

Problem& refuse_node(Opening& o, uint32_t tree, uint32_t node) {
  return o.refuse_in(kSectionNodes).add("tree ").add(tree).add(" node ").add(node).add(": ");
}

// Why a node cannot stand at `at` (nullptr: it can).
const char* node_fault(const TreeNode& n, const Subtree& at, uint32_t leaf_count) {
  if ((n.flags & ~kNodeLeaf) != 0) return "unknown flags";
  if (n.flags & kNodeLeaf) {
    if (at.end != at.begin + 1) return "a leaf where the preorder needs a split";
    if (n.next >= leaf_count) return "leaf index past the tree's leaves";
    if (n.u[0] | n.u[1] | n.v[0] | n.v[1] | n.threshold_mm) return "a leaf's probes are not 0";
    return nullptr;
  }
  if (n.next <= at.begin + 1 || n.next >= at.end) {
    return "next is not inside its subtree after the left child";
  }
  if (!probe_in_range(n.u) || !probe_in_range(n.v)) return "a probe offset beyond 4000 mm";
  return nullptr;
}

// Walks tree `t` in preorder; its deepest path's node count in *depth.
bool check_tree(Opening& o, uint32_t t, const TreeNode* nodes, const TreeEntry& e,
                uint32_t* depth) {
  const uint32_t limit = o.view.settings->max_tree_depth;  // <= kMaxTreeDepth
  Subtree pending[kMaxTreeDepth];
  uint32_t waiting = 0;
  Subtree at = {0, e.node_count, 1};
  *depth = 0;
  for (;;) {
    if (at.depth > limit) {
      refuse_node(o, t, at.begin).add("a path longer than max_tree_depth ").add(limit);
      return false;
    }
    const TreeNode& n = nodes[at.begin];
    if (const char* fault = node_fault(n, at, e.leaf_count)) {
      refuse_node(o, t, at.begin).add(fault);
      return false;
    }
    if (n.flags & kNodeLeaf) {
      if (at.depth > *depth) *depth = at.depth;
      if (waiting == 0) return true;  // the preorder covered [0, node_count)
      at = pending[--waiting];
      continue;
    }
    // Splits on the path above `at` each left at most one subtree waiting, and the path is
    // shorter than `limit`, so `waiting` stays below kMaxTreeDepth.
    pending[waiting++] = {n.next, at.end, at.depth + 1};
    at = {at.begin + 1, n.next, at.depth + 1};
  }
}

}  // namespace

bool check_trees(Opening& o) {
  const container::SectionBytes trees = container::find_section(o.view.file, kSectionTrees);
  if (!trees.data || trees.count == 0) {  // the table check held the count to kMaxTrees
    o.problem->refuse(PUPPET_ERROR_SECTION_CONTENT)
        .add("the tracker needs section 3 (trees) with 1 to 8 records");
    return false;
  }
  const TreeEntry* entries = reinterpret_cast<const TreeEntry*>(trees.data);
  uint32_t node_end = 0, leaf_end = 0;
  for (uint32_t t = 0; t < trees.count; ++t) {
    const TreeEntry& e = entries[t];
    if (e.first_node != node_end || e.first_leaf != leaf_end || e.node_count == 0 ||
        e.leaf_count == 0 || e.node_count > (1u << 24) || e.leaf_count > (1u << 24)) {
      o.refuse_in(kSectionTrees)
          .add("tree ")
          .add(t)
          .add(": nodes from ")
          .add(e.first_node)
          .add(" and leaves from ")
          .add(e.first_leaf)
          .add(", expected ")
          .add(node_end)
          .add(" and ")
          .add(leaf_end)
          .add(", at least one of each");
      return false;
    }
    node_end += e.node_count;  // each below 2^24 and at most 8 trees: no overflow
    leaf_end += e.leaf_count;
  }
  container::SectionBytes nodes;
  if (!o.require(kSectionNodes, node_end, &nodes)) return false;
  const TreeNode* all = reinterpret_cast<const TreeNode*>(nodes.data);
  uint32_t deepest = 0;
  for (uint32_t t = 0; t < trees.count; ++t) {
    uint32_t depth = 0;
    if (!check_tree(o, t, all + entries[t].first_node, entries[t], &depth)) return false;
    if (depth > deepest) deepest = depth;
  }
  o.view.trees = entries;
  o.view.tree_count = trees.count;
  o.view.nodes = all;
  o.view.node_count = node_end;
  o.view.leaf_count = leaf_end;
  o.view.tree_depth = deepest;
  return true;
}

}  // namespace puppet::rt::tracker
