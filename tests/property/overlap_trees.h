// Trees of heavy overlap for the classification lever's tests (property: against the oracle;
// gpu_renderer: GLSL against the CPU): a base minus, intersected with, or united with balanced
// unions of dozens of cutters whose volumes add up to more than the base's, some flush with the
// base's faces (exactly, and to a few ulps), others rotated and scaled; plus rays aimed at the
// flush faces. Deterministic per seed.
#pragma once
#include <cmath>
#include <random>
#include <vector>

#include "core/tree.h"
#include "test_helpers.h"

namespace csgray::test::overlap {

inline double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// A balanced binary union over ids[lo, hi): the shape the optimizer gives a union of cutters, so
// the second operand of the base's difference is an operation (where the lever applies) also in
// the unoptimized scene.
inline uint32_t balanced_union(Tree& tree, const std::vector<uint32_t>& ids, size_t lo, size_t hi) {
    if (hi - lo == 1) return ids[lo];
    size_t mid = (lo + hi) / 2;
    return tree.add_operation(NodeKind::Union, {balanced_union(tree, ids, lo, mid), balanced_union(tree, ids, mid, hi)});
}

inline Primitive leaf(PrimitiveKind kind, const Affine& transform, uint32_t& index) {
    Primitive p;
    p.kind = kind;
    p.transform = transform;
    p.input_index = index++;
    return p;
}

// Cutters in the base [0,4]^3: spheres, rotated boxes and cones, and boxes flush with the base's
// top (z = 4) or side (x = 0), exactly or to rounding.
inline std::vector<uint32_t> cutters(Tree& tree, std::mt19937_64& rng, int count, uint32_t& index) {
    std::vector<uint32_t> ids;
    for (int i = 0; i < count; ++i) {
        int kind = int(uniform(rng, 0, 6));
        Vec3 c{uniform(rng, 0, 4), uniform(rng, 0, 4), uniform(rng, 0, 4)};
        Affine t;
        if (kind <= 2) {
            double r = uniform(rng, 0.5, 1.3);
            t = Affine::translation(c) * Affine::scaling({r, r, r});
            ids.push_back(tree.add_leaf(leaf(PrimitiveKind::Sphere, t, index)));
        } else if (kind == 3) {
            t = Affine::translation(c) * test::random_axis_rotation(rng) *
                Affine::scaling({uniform(rng, 0.4, 1.5), uniform(rng, 0.4, 1.5), uniform(rng, 0.4, 1.5)});
            ids.push_back(tree.add_leaf(leaf(uniform(rng, 0, 1) < 0.5 ? PrimitiveKind::Box : PrimitiveKind::Cone, t, index)));
        } else {
            // Flush with the top (or, mirrored, the side x = 0): dyadic sizes make the face land
            // exactly on 4 (or 0); an odd depth lands it a few ulps off.
            double depth = kind == 4 ? 0.5 * (1 + int(uniform(rng, 0, 4))) : uniform(rng, 0.3, 2.0);
            Vec3 size{0.5 * (1 + int(uniform(rng, 0, 4))), 0.5 * (1 + int(uniform(rng, 0, 4))), depth};
            Vec3 at{0.5 * int(uniform(rng, 0, 6)), 0.5 * int(uniform(rng, 0, 6)), 4 - depth};
            if (uniform(rng, 0, 1) < 0.3) std::swap(size.x, size.z), at = {0, at.y, at.x};
            t = Affine::translation(at) * Affine::scaling(size);
            ids.push_back(tree.add_leaf(leaf(PrimitiveKind::Box, t, index)));
        }
    }
    return ids;
}

// Shapes: 0 base minus cutters (the cheese), 1 base intersected with a union of blobs, 2 a union
// of blobs alone (the union's exits are classified), 3 (blobs minus cutters) minus cutters,
// 4 base minus (cutters minus a box): a difference inside the classified subtree.
inline Tree overlap_tree(uint64_t seed) {
    std::mt19937_64 rng(seed);
    Tree tree;
    uint32_t index = 0;
    int shape = int(seed % 5);
    int count = 8 + int(uniform(rng, 0, 40));
    uint32_t base = tree.add_leaf(leaf(PrimitiveKind::Box, Affine::scaling({4, 4, 4}), index));
    std::vector<uint32_t> a = cutters(tree, rng, count, index);
    uint32_t u = balanced_union(tree, a, 0, a.size());
    if (shape == 0) {
        tree.root = tree.add_operation(NodeKind::Difference, {base, u});
    } else if (shape == 1) {
        tree.root = tree.add_operation(NodeKind::Intersection, {base, u});
    } else if (shape == 2) {
        tree.root = u;
    } else if (shape == 3) {
        std::vector<uint32_t> b = cutters(tree, rng, count / 2 + 1, index);
        uint32_t inner = tree.add_operation(NodeKind::Difference, {u, balanced_union(tree, b, 0, b.size())});
        std::vector<uint32_t> c = cutters(tree, rng, count / 3 + 1, index);
        tree.root = tree.add_operation(NodeKind::Difference, {inner, balanced_union(tree, c, 0, c.size())});
    } else {
        uint32_t core = tree.add_leaf(leaf(PrimitiveKind::Box, Affine::translation({1, 1, 1}) * Affine::scaling({2, 2, 2}), index));
        tree.root = tree.add_operation(NodeKind::Difference, {base, tree.add_operation(NodeKind::Difference, {u, core})});
    }
    return tree;
}

// Random rays, plus rays straight down onto the top and along x onto the side, where the flush
// cutters' faces coincide with the base's.
inline std::vector<Ray> rays_for(uint64_t seed, const Box& bounds, int count) {
    std::vector<Ray> rays = test::random_rays(seed, bounds, count);
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
    for (int i = 0; i < count / 2; ++i) {
        Vec3 p{uniform(rng, 0, 4), uniform(rng, 0, 4), uniform(rng, 0, 4)};
        Ray r;
        if (i % 2 == 0) {
            r.origin = {p.x, p.y, 9};
            r.direction = {i % 4 == 0 ? 0.0 : uniform(rng, -0.2, 0.2), i % 4 == 0 ? 0.0 : uniform(rng, -0.2, 0.2), -1};
        } else {
            r.origin = {-5, p.y, p.z};
            r.direction = {1, i % 4 == 1 ? 0.0 : uniform(rng, -0.2, 0.2), 0};
        }
        rays.push_back(r);
    }
    return rays;
}

}  // namespace csgray::test::overlap
