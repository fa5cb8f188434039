// The single-hit tracer's first hit equals the all-intersections oracle's on random trees:
// every primitive kind, random rotations, non-uniform scales and mirrors, all three operations,
// n-ary nodes, rays from outside and inside. Fixed seeds; a failure prints the seed, the ray and
// the smallest tree that still fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/flatten.h"
#include "core/kernel.h"
#include "cpu_reference/embree_renderer.h"
#include "optimizer/optimize.h"
#include "oracle/oracle_renderer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

const int kTrees = test::property_cases(2000);
constexpr int kRaysPerTree = 500;
constexpr double kRequiredAgreement = 0.9999;

using test::trace_kernel;  // the kernel on the whole tree, without Embree: the path the GPU tracer takes
using test::trace_with;

enum class Path { Embree, Kernel };

// Variations that exercise more of the traversal: the optimized tree (the one users trace),
// leaves spread apart (disjoint boxes: culling and the far-operand skip fire often), rays that
// start at a random tmin.
struct Variant {
    bool optimized = false;
    double spread = 1.0;
    bool random_tmin = false;
};

FlatScene scene_for(const Tree& tree, const Variant& v) { return v.optimized ? optimizer::optimize(tree) : flatten(tree); }

bool fails_on_ray(const Tree& tree, const Ray& ray, Path path, const Variant& v) {
    // The oracle judges the tree as written; the tracer runs on the variant's scene.
    FlatScene truth = flatten(tree);
    FlatScene scene = scene_for(tree, v);
    OracleRenderer oracle(truth);
    std::vector<Ray> rays{ray};
    RayHit expected = trace_with(oracle, rays)[0];
    RayHit got;
    if (path == Path::Embree) {
        EmbreeRenderer cpu(scene);
        got = trace_with(cpu, rays)[0];
    } else {
        uint64_t aborted = 0;
        got = trace_kernel(scene, rays, &aborted)[0];
    }
    return !test::same_first_hit(got, expected);
}

void run_property(Path path, const Variant& variant = {}) {
    uint64_t total = 0, mismatches = 0, hits = 0, aborted = 0;
    struct Failure {
        uint64_t seed;
        Ray ray;
        std::string what;
    };
    std::vector<Failure> failures;
    for (uint64_t seed = 1; seed <= uint64_t(kTrees); ++seed) {
        test::RandomTreeOptions tree_options;
        tree_options.spread = variant.spread;
        Tree tree = test::random_tree(seed, tree_options);
        FlatScene truth = flatten(tree);
        FlatScene scene = scene_for(tree, variant);
        std::vector<Ray> rays = test::random_rays(seed * 7919 + 17, truth.bounds, kRaysPerTree);
        if (variant.random_tmin) {
            std::mt19937_64 rng(seed);
            double reach = truth.bounds.diagonal();
            for (Ray& r : rays) r.tmin = std::uniform_real_distribution<double>(0, reach)(rng);
        }
        OracleRenderer oracle(truth);
        std::vector<RayHit> expected = trace_with(oracle, rays);
        std::vector<RayHit> got;
        if (path == Path::Embree) {
            EmbreeRenderer cpu(scene);
            TraceStats stats;
            got.resize(rays.size());
            EXPECT_TRUE(cpu.trace(rays, got, stats).ok);
            aborted += stats.aborted;
        } else {
            got = trace_kernel(scene, rays, &aborted);
        }
        for (size_t i = 0; i < rays.size(); ++i) {
            ++total;
            hits += expected[i].hit();
            if (test::same_first_hit(got[i], expected[i])) continue;
            ++mismatches;
            if (failures.size() < 3) failures.push_back({seed, rays[i], test::describe(rays[i], got[i], expected[i])});
        }
    }
    for (const Failure& f : failures) {
        test::RandomTreeOptions tree_options;
        tree_options.spread = variant.spread;
        Tree small = test::shrink_tree(test::random_tree(f.seed, tree_options),
                                       [&](const Tree& t) { return fails_on_ray(t, f.ray, path, variant); });
        std::printf("mismatch: tree seed %llu, %s (single-hit vs oracle)\nsmallest failing tree:\n%s\n",
                    (unsigned long long)f.seed, f.what.c_str(), test::to_csg_text(small).c_str());
    }
    double agreement = 1.0 - double(mismatches) / double(total);
    std::printf("%llu rays (%llu hit), %llu mismatches, agreement %.6f%%, %llu aborted\n", (unsigned long long)total,
                (unsigned long long)hits, (unsigned long long)mismatches, 100 * agreement, (unsigned long long)aborted);
    EXPECT_GE(agreement, kRequiredAgreement);
    EXPECT_EQ(aborted, 0u);
    // Guards against a generator that stopped producing geometry: many rays must hit something
    // (fewer when leaves are spread apart and rays start late).
    EXPECT_GT(hits, variant.spread > 1 || variant.random_tmin ? total / 10 : total / 4);
}

TEST(SingleHit, EmbreeRendererMatchesOracleOnRandomTrees) { run_property(Path::Embree); }

TEST(SingleHit, KernelOnWholeTreeMatchesOracleOnRandomTrees) { run_property(Path::Kernel); }

TEST(SingleHit, OptimizedSpreadTreesWithRandomTminMatchOracle) {
    run_property(Path::Embree, {true, 4.0, true});
}

TEST(SingleHit, KernelOnOptimizedTreesMatchesOracle) { run_property(Path::Kernel, {true, 1.0, false}); }

}  // namespace
}  // namespace csgray
