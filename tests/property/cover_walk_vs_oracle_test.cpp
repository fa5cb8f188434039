// The covered-stretch walk (core/shared/csg_cover_walk.glsl.h, docs/traversal.md "Walking the
// covered stretch") against the all-intersections oracle, on chains of differences whose cutters
// are unions of heavy overlap (the dense cheese's shape), flush with the base and with each other
// exactly and to rounding, tori among them, an intersection inside a group (the walk gives up),
// and unions of groups; as written and optimized, from outside and from random tmins. The kernel
// with the lever (the walk) must agree with the oracle at least as often as without it, and take
// fewer steps. Fixed seeds; a failure prints the seed, the ray and the tree.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/flatten.h"
#include "core/kernel.h"
#include "optimizer/optimize.h"
#include "oracle/oracle_renderer.h"
#include "property/chain_trees.h"
#include "property/lever_vs_oracle.h"
#include "property/side_by_side.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// Rays down the abutting rows (along x, through their shared faces) and straight down, besides
// the overlap rays (random, and at the flush top and side).
std::vector<Ray> chain_rays(uint64_t seed, const Box& bounds, int count) {
    std::vector<Ray> rays = test::overlap::rays_for(seed, bounds, count);
    std::mt19937_64 rng(seed + 99);
    for (int i = 0; i < count / 4; ++i) {
        Ray r;
        r.origin = {-3, 0.5 * int(test::overlap::uniform(rng, 0, 8)) + 0.375, 0.5 * int(test::overlap::uniform(rng, 0, 8)) + 0.375};
        r.direction = {1, i % 2 == 0 ? 0.0 : test::overlap::uniform(rng, -1e-9, 1e-9), 0};
        rays.push_back(r);
    }
    return rays;
}

void run(bool optimized, bool random_tmin, uint64_t first_seed) {
    test::LeverCase c;
    c.lever_name = "walk";
    c.first_seed = first_seed;
    c.trees = test::property_cases(70);
    c.optimized = optimized;
    c.random_tmin = random_tmin;
    c.min_hits_divisor = 5;
    test::expect_lever_matches_oracle(c, test::chain::chain_tree,
                                      [](uint64_t seed, const Box& b) { return chain_rays(seed * 7919 + 11, b, 200); });
}

TEST(CoverWalk, ChainsOfOverlappingUnionsMatchOracle) { run(false, false, 1); }

TEST(CoverWalk, OptimizedChainsMatchOracle) { run(true, false, 1001); }

TEST(CoverWalk, OptimizedChainsFromRandomTminMatchOracle) { run(true, true, 2001); }

// GpuCoverWalk.*'s scene: twenty chain trees in one root union, as written (fewer rays), so
// union frames wait below each chain (the walk must not take them for part of it).
TEST(CoverWalk, ChainsSideBySideInOneUnionMatchOracle) {
    std::vector<Box> bounds;
    Tree tree = test::chain::side_by_side(20, bounds);
    FlatScene scene = flatten(tree);
    std::vector<Ray> rays = test::side_by_side_rays(
        bounds, [](size_t k, const Box& b) { return test::overlap::rays_for(k * 37 + 3, b, 120); });
    OracleRenderer oracle(scene);
    std::vector<RayHit> expected = test::trace_with(oracle, rays);
    test::LeverTally on, off;
    std::vector<RayHit> with = test::trace_with_lever(scene, rays, true, on);
    std::vector<RayHit> without = test::trace_with_lever(scene, rays, false, off);
    for (size_t i = 0; i < rays.size(); ++i) {
        on.mismatches += !test::same_first_hit(with[i], expected[i]);
        off.mismatches += !test::same_first_hit(without[i], expected[i]);
        if (!test::same_first_hit(with[i], expected[i]) && on.mismatches <= 3)
            std::printf("mismatch: %s (walk vs oracle)\n", test::describe(rays[i], with[i], expected[i]).c_str());
    }
    std::printf("%zu rays: walk %llu mismatches, %llu steps; traced %llu mismatches, %llu steps\n", rays.size(),
                (unsigned long long)on.mismatches, (unsigned long long)on.iterations,
                (unsigned long long)off.mismatches, (unsigned long long)off.iterations);
    EXPECT_EQ(on.mismatches, 0u);
    EXPECT_LE(on.mismatches, off.mismatches);
    EXPECT_EQ(on.aborted, 0u);
    EXPECT_LT(on.iterations, off.iterations);
}

}  // namespace
}  // namespace csgray
