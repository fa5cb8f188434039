// Positive form (the paper's 2.3.1): only union and intersection, complements at the leaves.
// x - y = x ∩ ¬y, ¬(x ∪ y) = ¬x ∩ ¬y, ¬(x ∩ y) = ¬x ∪ ¬y. In this form every treelet of one
// operation may be reordered freely, which is what the spatial optimizer needs.
#pragma once
#include <vector>

#include "core/flatten.h"

namespace csgray::optimizer {

struct PositiveNode {
    NodeKind kind = NodeKind::Leaf;  // Leaf, Union or Intersection only
    uint32_t left = kNoIndex, right = kNoIndex;
    uint32_t primitive = kNoIndex;  // leaves
    bool negated = false;           // leaves: the complement of the primitive
    Box box;  // leaves: the primitive's own (uncomplemented) bounds, as the paper's SAH uses them
    // >= 0: this node is the root of that object (BinaryTree::objects); treelets stop at it and
    // rotations never change its set, so the object stays one subtree.
    int32_t object = -1;
};

struct PositiveTree {
    std::vector<PositiveNode> nodes;
    uint32_t root = kNoIndex;
    std::vector<uint32_t> objects;  // per object its root node, kNoIndex when empty
};

// Pre-order push of complements; iterative.
PositiveTree to_positive(const BinaryTree& tree);

// Back to union/intersection/difference without complements (post-order: each subtree comes
// back as itself or as the complement of a general tree, and its parent absorbs the complement
// into a difference or a De Morgan swap), with Cameron bounds recomputed and empty subtrees
// dropped. `out`'s node buffer is reused (cleared, capacity kept). Returns false if the root would be a complement (an unbounded set), which a
// positive form of a bounded input never yields.
bool to_general(const PositiveTree& tree, BinaryTree& out);

// The nodes of the subtree under `root` (the whole tree by default), children before parents
// (left subtree, right subtree, node); iterative.
std::vector<uint32_t> post_order(const PositiveTree& tree, uint32_t root = kNoIndex);

// The tree cut below `depth`: the roots of the disjoint subtrees holding every node deeper than
// that, and the nodes above them in post-order. A pass whose work at a node reads and writes
// only that node's subtree can run the subtrees in parallel and then the top, with the same
// result as one post-order pass.
struct SubtreeCut {
    std::vector<uint32_t> subtrees;
    std::vector<uint32_t> top_post_order;
};
SubtreeCut cut_below(const PositiveTree& tree, uint32_t depth);

}  // namespace csgray::optimizer
