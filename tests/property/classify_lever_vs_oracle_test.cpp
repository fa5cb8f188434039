// The classification lever (docs/traversal.md, "Classifying instead of tracing") against the
// all-intersections oracle, on trees made of heavy overlap: a base minus, intersected with, or
// united with balanced unions of dozens of cutters whose volumes add up to more than the base's,
// some of them flush with the base's faces (exactly, as axis-aligned boxes under dyadic
// translations, and to a few ulps, as a computed offset), others rotated and scaled. The lever
// decides by point membership where tracing would find the second operand's first hit; where a
// boundary lies within the flush window it must fall back, so the oracle's flush clustering
// judges every ray. Fixed seeds; a failure prints the seed, the ray and the tree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/flatten.h"
#include "core/kernel.h"
#include "optimizer/optimize.h"
#include "oracle/oracle_renderer.h"
#include "property/overlap_trees.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using namespace test::overlap;

struct Tally {
    uint64_t total = 0, hits = 0, mismatches = 0, aborted = 0, iterations = 0;
};

std::vector<RayHit> trace(const FlatScene& scene, const std::vector<Ray>& rays, bool lever, Tally& tally) {
    std::vector<RayHit> hits(rays.size());
    kernel::TraceContext ctx(scene);
    ctx.view().classify_lever = lever;
    for (size_t i = 0; i < rays.size(); ++i) {
        kernel::CsgStats st{};
        const Ray& r = rays[i];
        kernel::CsgHit h = kernel::trace(ctx.view(), {r.origin.x, r.origin.y, r.origin.z},
                                         {r.direction.x, r.direction.y, r.direction.z}, r.tmin, 0,
                                         default_iteration_bound(scene), st);
        tally.aborted += st.aborted;
        tally.iterations += st.iterations;
        hits[i] = to_ray_hit(scene, h);
    }
    return hits;
}

void run(bool optimized, bool random_tmin) {
    const int trees = test::property_cases(150);
    Tally on, off;
    int printed = 0;
    for (uint64_t seed = 1; seed <= uint64_t(trees); ++seed) {
        Tree tree = overlap_tree(seed);
        FlatScene truth = flatten(tree);
        FlatScene scene = optimized ? optimizer::optimize(tree) : flatten(tree);
        std::vector<Ray> rays = rays_for(seed * 7919 + 3, truth.bounds, 200);
        if (random_tmin) {
            std::mt19937_64 rng(seed);
            for (Ray& r : rays) r.tmin = uniform(rng, 0, 8);
        }
        OracleRenderer oracle(truth);
        std::vector<RayHit> expected = test::trace_with(oracle, rays);
        std::vector<RayHit> with = trace(scene, rays, true, on);
        std::vector<RayHit> without = trace(scene, rays, false, off);
        for (size_t i = 0; i < rays.size(); ++i) {
            ++on.total;
            ++off.total;
            on.hits += expected[i].hit();
            off.mismatches += !test::same_first_hit(without[i], expected[i]);
            if (test::same_first_hit(with[i], expected[i])) continue;
            ++on.mismatches;
            if (printed++ < 3)
                std::printf("mismatch: tree seed %llu, %s (lever vs oracle)\n%s\n", (unsigned long long)seed,
                            test::describe(rays[i], with[i], expected[i]).c_str(), test::to_csg_text(tree).c_str());
        }
    }
    std::printf("%llu rays (%llu hit): lever %llu mismatches, %llu steps; traced %llu mismatches, %llu steps\n",
                (unsigned long long)on.total, (unsigned long long)on.hits, (unsigned long long)on.mismatches,
                (unsigned long long)on.iterations, (unsigned long long)off.mismatches, (unsigned long long)off.iterations);
    EXPECT_GE(1.0 - double(on.mismatches) / double(on.total), 0.9999);
    EXPECT_LE(on.mismatches, off.mismatches);
    EXPECT_EQ(on.aborted, 0u);
    EXPECT_GT(on.hits, on.total / 4);
    // The lever must have fired: classifying instead of tracing saves automaton steps here.
    EXPECT_LT(on.iterations, off.iterations);
}

TEST(ClassifyLever, MatchesOracleOnHeavyOverlap) { run(false, false); }

TEST(ClassifyLever, OptimizedTreesWithRandomTminMatchOracle) { run(true, true); }

}  // namespace
}  // namespace csgray
