// A kernel lever (classify_lever: the classification and the covered-stretch walk) against the
// all-intersections oracle on random trees: with the lever the kernel must agree with the oracle
// at least as often as without it, abort no ray and take fewer automaton steps. Fixed seeds; a
// failure prints the seed, the ray and the tree.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "core/flatten.h"
#include "core/kernel.h"
#include "optimizer/optimize.h"
#include "oracle/oracle_renderer.h"
#include "property/overlap_trees.h"
#include "test_helpers.h"

namespace csgray::test {

struct LeverTally {
    uint64_t total = 0, hits = 0, mismatches = 0, aborted = 0, iterations = 0;
};

// The C++ kernel with the lever on or off, counting its steps.
inline std::vector<RayHit> trace_with_lever(const FlatScene& scene, const std::vector<Ray>& rays, bool lever,
                                            LeverTally& tally) {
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

struct LeverCase {
    const char* lever_name = "lever";  // in the printed lines
    uint64_t first_seed = 1;
    int trees = 0;
    bool optimized = false;
    bool random_tmin = false;  // each ray starts at a random t in [0, 8]
    uint64_t min_hits_divisor = 4;  // at least total / this many rays hit
};

// make_tree(seed) -> Tree; make_rays(seed, bounds) -> rays for the tree as written.
template <class MakeTree, class MakeRays>
void expect_lever_matches_oracle(const LeverCase& c, MakeTree make_tree, MakeRays make_rays) {
    LeverTally on, off;
    int printed = 0;
    for (uint64_t seed = c.first_seed; seed < c.first_seed + uint64_t(c.trees); ++seed) {
        Tree tree = make_tree(seed);
        FlatScene truth = flatten(tree);
        FlatScene scene = c.optimized ? optimizer::optimize(tree) : flatten(tree);
        std::vector<Ray> rays = make_rays(seed, truth.bounds);
        if (c.random_tmin) {
            std::mt19937_64 rng(seed);
            for (Ray& r : rays) r.tmin = overlap::uniform(rng, 0, 8);
        }
        OracleRenderer oracle(truth);
        std::vector<RayHit> expected = trace_with(oracle, rays);
        std::vector<RayHit> with = trace_with_lever(scene, rays, true, on);
        std::vector<RayHit> without = trace_with_lever(scene, rays, false, off);
        for (size_t i = 0; i < rays.size(); ++i) {
            ++on.total;
            ++off.total;
            on.hits += expected[i].hit();
            off.mismatches += !same_first_hit(without[i], expected[i]);
            if (same_first_hit(with[i], expected[i])) continue;
            ++on.mismatches;
            if (printed++ < 3)
                std::printf("mismatch: tree seed %llu, %s (%s vs oracle)\n%s\n", (unsigned long long)seed,
                            describe(rays[i], with[i], expected[i]).c_str(), c.lever_name, to_csg_text(tree).c_str());
        }
    }
    std::printf("%llu rays (%llu hit): %s %llu mismatches, %llu steps; traced %llu mismatches, %llu steps\n",
                (unsigned long long)on.total, (unsigned long long)on.hits, c.lever_name,
                (unsigned long long)on.mismatches, (unsigned long long)on.iterations,
                (unsigned long long)off.mismatches, (unsigned long long)off.iterations);
    EXPECT_GE(1.0 - double(on.mismatches) / double(on.total), 0.9999);
    EXPECT_LE(on.mismatches, off.mismatches);
    EXPECT_EQ(on.aborted, 0u);
    EXPECT_GT(on.hits, on.total / c.min_hits_divisor);
    // The lever must have fired: classifying or walking instead of tracing saves steps here.
    EXPECT_LT(on.iterations, off.iterations);
}

}  // namespace csgray::test
