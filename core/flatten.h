// Tree -> FlatScene: binarises n-ary operations (left-deep, as OpenSCAD evaluates them), drops
// empty subtrees, computes Cameron bounds, and lays the result out in pre-order for the tracers.
#pragma once
#include "core/flat_scene.h"
#include "core/tree.h"

namespace csgray {

// Binary tree in index form, the shape the optimizer works on before the final layout.
struct BinaryNode {
    NodeKind kind = NodeKind::Leaf;
    uint32_t left = kNoIndex, right = kNoIndex;  // operations
    uint32_t primitive = kNoIndex;               // leaves: index into Tree::primitives
    Box box;
};

struct BinaryTree {
    std::vector<BinaryNode> nodes;
    uint32_t root = kNoIndex;  // kNoIndex: empty
    // With FlattenOptions::root_operands_as_objects: per operand of the root union (in input
    // order) the node of its subtree, kNoIndex where it is empty. Optimizers keep these intact.
    std::vector<uint32_t> objects;
};

struct FlattenOptions {
    // Keep each operand of the root union as its own object (FlatScene::objects), e.g. so that
    // satellites can move independently.
    bool root_operands_as_objects = false;
};

// Binarise and prune. A subtree is empty when it has no primitive, when an intersection's
// bounds do not overlap, or when a primitive's transform is singular (a zero-volume solid).
BinaryTree binarize(const Tree& tree, const FlattenOptions& options = {});

// Pre-order layout of a binary tree plus primitive, plane and mesh arrays.
FlatScene layout(const Tree& tree, const BinaryTree& bin);

// binarize + layout: the unoptimized scene.
FlatScene flatten(const Tree& tree, const FlattenOptions& options = {});

// Per primitive of `tree`: 1 when it lies on the subtracted side of an odd number of differences
// on its path from the root (its surface shows in the result as a cut face), else 0.
std::vector<uint8_t> cut_primitives(const Tree& tree);

}  // namespace csgray
