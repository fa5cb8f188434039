// Trees for the covered-stretch walk (core/shared/csg_cover_walk.glsl.h): a base minus a chain of
// differences, each cutting a balanced union of heavily overlapping cutters (the dense cheese's
// shape after the optimizer: block - G1 - G2 - ...), cutters flush with the base and with each
// other (abutting dyadic boxes exactly; odd sizes to rounding), tori among them (not convex: a
// leaf entered again), a leaf cutter at the bottom of the chain, sometimes an intersection inside
// a group (where the walk must give up), and unions of such groups (the union's own walk).
// Deterministic per seed.
#pragma once
#include <algorithm>
#include <random>
#include <vector>

#include "core/flatten.h"
#include "property/overlap_trees.h"
#include "property/side_by_side.h"

namespace csgray::test::chain {

using overlap::balanced_union;
using overlap::leaf;
using overlap::uniform;

// Cutters around the base [0,4]^3: overlap's mix, plus boxes abutting each other along x on a
// dyadic grid (one's exit is the next one's entry, exactly) and tori.
inline std::vector<uint32_t> group(Tree& tree, std::mt19937_64& rng, int count, uint32_t& index) {
    std::vector<uint32_t> ids = overlap::cutters(tree, rng, count, index);
    if (uniform(rng, 0, 1) < 0.5) {
        // A row of abutting boxes through the base: the union is covered across their shared faces.
        double y = 0.5 * int(uniform(rng, 0, 7)), z = 0.5 * int(uniform(rng, 0, 7));
        for (int k = 0; k < 3; ++k)
            ids.push_back(tree.add_leaf(leaf(PrimitiveKind::Box, Affine::translation({0.5 + 1.0 * k, y, z}) * Affine::scaling({1, 0.75, 0.75}), index)));
    }
    if (uniform(rng, 0, 1) < 0.4) {
        Primitive p = leaf(PrimitiveKind::Torus,
                           Affine::translation({uniform(rng, 0, 4), uniform(rng, 0, 4), uniform(rng, 0, 4)}) *
                               test::random_axis_rotation(rng) * Affine::scaling({1.2, 1.2, 1.2}),
                           index);
        p.torus_minor = uniform(rng, 0.25, 0.6);
        ids.push_back(tree.add_leaf(p));
    }
    std::shuffle(ids.begin(), ids.end(), rng);
    return ids;
}

// Shapes: 0-2 base - G1 - ... - Gk (k = 2..8), 1 also with a leaf cutter at the chain's bottom,
// 2 with an intersection inside one group; 3 a union of groups (left-deep); 4 the chain with a
// union base (two overlapping boxes).
inline Tree chain_tree(uint64_t seed) {
    std::mt19937_64 rng(seed * 0x9e3779b97f4a7c15ull + 17);
    Tree tree;
    uint32_t index = 0;
    int shape = int(seed % 5);
    int groups = 2 + int(uniform(rng, 0, 7));
    uint32_t node = 0;
    if (shape == 4) {
        uint32_t a = tree.add_leaf(leaf(PrimitiveKind::Box, Affine::scaling({4, 4, 2.5}), index));
        uint32_t b = tree.add_leaf(leaf(PrimitiveKind::Box, Affine::translation({0, 0, 1.5}) * Affine::scaling({4, 4, 2.5}), index));
        node = tree.add_operation(NodeKind::Union, {a, b});
    } else if (shape != 3) {
        node = tree.add_leaf(leaf(PrimitiveKind::Box, Affine::scaling({4, 4, 4}), index));
    }
    if (shape == 1)
        node = tree.add_operation(NodeKind::Difference,
                                  {node, tree.add_leaf(leaf(PrimitiveKind::Sphere, Affine::translation({2, 2, 4}) * Affine::scaling({1.1, 1.1, 1.1}), index))});
    for (int g = 0; g < groups; ++g) {
        std::vector<uint32_t> ids = group(tree, rng, 3 + int(uniform(rng, 0, 22)), index);
        if (shape == 2 && g == groups / 2) {
            uint32_t a = tree.add_leaf(leaf(PrimitiveKind::Sphere, Affine::translation({2, 2, 2}) * Affine::scaling({1.5, 1.5, 1.5}), index));
            uint32_t b = tree.add_leaf(leaf(PrimitiveKind::Box, Affine::translation({1, 1, 1}) * Affine::scaling({2.5, 2.5, 2.5}), index));
            ids.push_back(tree.add_operation(NodeKind::Intersection, {a, b}));
        }
        uint32_t u = balanced_union(tree, ids, 0, ids.size());
        if (shape == 3)
            node = g == 0 ? u : tree.add_operation(NodeKind::Union, {node, u});
        else
            node = tree.add_operation(NodeKind::Difference, {node, u});
    }
    tree.root = node;
    return tree;
}

// Several chain trees side by side (each fits in [-3, 7]^3) in one scene: one shader build.
inline Tree side_by_side(int count, std::vector<Box>& bounds) {
    return test::side_by_side(count, chain_tree, bounds);
}

}  // namespace csgray::test::chain
