// The C++ covered-stretch walk's own forms (core/kernel_native.h: unions expanded two levels at a
// time through CsgWalkNode4, boxes tested in float with an outward margin) on the chain trees of
// cover_walk_vs_oracle_test.cpp: the same hits, bit for bit, as the walk one level at a time
// (what the context does without its walk nodes), in fewer steps; and against the oracle on the
// same trees moved far from the origin and seen from far away, where float rounding of the boxes
// is largest beside their padding. Fixed seeds; a failure prints the seed and the ray.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "core/flatten.h"
#include "core/kernel.h"
#include "optimizer/optimize.h"
#include "property/chain_trees.h"
#include "property/lever_vs_oracle.h"
#include "test_helpers.h"

namespace csgray {
namespace {

std::vector<kernel::CsgHit> trace_all(const kernel::CsgSceneView& view, const FlatScene& scene, const std::vector<Ray>& rays,
                                      uint64_t& steps) {
    std::vector<kernel::CsgHit> out;
    for (const Ray& r : rays) {
        kernel::CsgStats st{};
        out.push_back(kernel::trace(view, {r.origin.x, r.origin.y, r.origin.z}, {r.direction.x, r.direction.y, r.direction.z},
                                    r.tmin, 0, default_iteration_bound(scene), st));
        steps += st.iterations;
    }
    return out;
}

bool same_bits(const kernel::CsgHit& a, const kernel::CsgHit& b) {
    return a.leaf == b.leaf && a.enter == b.enter && std::memcmp(&a.t, &b.t, sizeof a.t) == 0 &&
           std::memcmp(&a.n, &b.n, sizeof a.n) == 0;
}

TEST(CoverWalkWide, SameHitsAsTheWalkOneLevelAtATime) {
    uint64_t wide_steps = 0, binary_steps = 0, rays_total = 0, hits = 0;
    for (uint64_t seed = 1; seed <= 60; ++seed) {
        Tree tree = test::chain::chain_tree(seed);
        for (bool optimized : {false, true}) {
            FlatScene scene = optimized ? optimizer::optimize(tree) : flatten(tree);
            std::vector<Ray> rays = test::overlap::rays_for(seed * 31 + 7, scene.bounds, 160);
            kernel::TraceContext wide(scene), binary(scene);
            ASSERT_EQ(wide.view().walk_nodes != nullptr, wide.view().cover_walk);
            binary.view().walk_nodes = nullptr;
            binary.view().walk_node_of = nullptr;
            std::vector<kernel::CsgHit> a = trace_all(wide.view(), scene, rays, wide_steps);
            std::vector<kernel::CsgHit> b = trace_all(binary.view(), scene, rays, binary_steps);
            for (size_t i = 0; i < rays.size(); ++i) {
                ++rays_total;
                hits += a[i].leaf != CSG_NONE;
                ASSERT_TRUE(same_bits(a[i], b[i])) << "seed " << seed << (optimized ? " optimized" : "") << ", ray " << i << ": t "
                                                   << a[i].t << " leaf " << a[i].leaf << " vs t " << b[i].t << " leaf " << b[i].leaf;
            }
        }
    }
    std::printf("%llu rays (%llu hit): wide walk %llu steps, one level at a time %llu\n", (unsigned long long)rays_total,
                (unsigned long long)hits, (unsigned long long)wide_steps, (unsigned long long)binary_steps);
    EXPECT_GT(hits, rays_total / 5);
    EXPECT_LT(wide_steps, binary_steps);
}

// The chain tree moved `offset` away from the origin (up to ~100 times its size).
Tree moved(uint64_t seed) {
    Tree tree = test::chain::chain_tree(seed);
    std::mt19937_64 rng(seed + 5);
    Vec3 offset{test::overlap::uniform(rng, -400, 400), test::overlap::uniform(rng, -400, 400), test::overlap::uniform(rng, -400, 400)};
    for (Primitive& p : tree.primitives) p.transform = Affine::translation(offset) * p.transform;
    return tree;
}

// The overlap rays for the moved tree, started up to 10^4 units back along themselves.
std::vector<Ray> far_rays(uint64_t seed, const Box& bounds) {
    Vec3 shift = bounds.min;  // the moved tree's corner; rays_for aims at [0, 4]^3 and the bounds
    Box local{bounds.min - shift, bounds.max - shift};
    std::vector<Ray> rays = test::overlap::rays_for(seed * 7919 + 3, local, 160);
    std::mt19937_64 rng(seed);
    for (Ray& r : rays) {
        r.origin = r.origin + shift - normalize(r.direction) * std::pow(10.0, test::overlap::uniform(rng, 0, 4));
    }
    return rays;
}

TEST(CoverWalkWide, FarFromTheOriginMatchesOracle) {
    test::LeverCase c;
    c.lever_name = "walk far";
    c.first_seed = 3001;
    c.trees = 40;
    c.optimized = true;
    c.min_hits_divisor = 6;
    test::expect_lever_matches_oracle(c, moved, far_rays);
}

}  // namespace
}  // namespace csgray
