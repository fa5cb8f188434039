// The optimized tree is the same solid: same point membership and same first hits as the
// input, on thousands of random trees (chains, bushy trees, n-ary nodes, all operations).
#include <gtest/gtest.h>

#include <tbb/parallel_for.h>

#include <atomic>
#include <random>

#include "core/flatten.h"
#include "oracle/oracle.h"
#include "optimizer/optimize.h"
#include "test_helpers.h"

namespace csgray {
namespace {

const int kTrees = test::property_cases(2000);
constexpr int kPointsPerTree = 10000;
constexpr int kRaysPerTree = 200;

TEST(Optimizer, SameSolidAsTheInputOnRandomTrees) {
    std::atomic<uint64_t> point_mismatch = 0, ray_mismatch = 0, points = 0, rays_total = 0, inside = 0, emptiness = 0;
    std::atomic<uint64_t> first_bad_seed = 0;
    auto note_bad = [&](uint64_t seed) {
        uint64_t expected = 0;
        first_bad_seed.compare_exchange_strong(expected, seed);
    };
    // Trees are independent: both cores share them.
    tbb::parallel_for(uint64_t(1), uint64_t(kTrees + 1), [&](uint64_t seed) {
        test::RandomTreeOptions opt;
        opt.nary_probability = (seed % 3 == 0) ? 0.6 : 0.2;  // bushier n-ary trees every third seed
        Tree tree = test::random_tree(seed, opt);
        FlatScene input = flatten(tree);
        FlatScene optimized = optimizer::optimize(tree);
        if (input.empty() != optimized.empty()) {
            ++emptiness;
            note_bad(seed);
        }
        if (input.empty() || optimized.empty()) return;
        std::mt19937_64 rng(seed * 31 + 7);
        Box b = input.bounds;
        // Sample a box a little larger than the bounds, so outside points count too.
        Vec3 pad = b.extent() * 0.1;
        std::uniform_real_distribution<double> ux(b.min.x - pad.x, b.max.x + pad.x), uy(b.min.y - pad.y, b.max.y + pad.y),
            uz(b.min.z - pad.z, b.max.z + pad.z);
        for (int i = 0; i < kPointsPerTree; ++i) {
            Vec3 p{ux(rng), uy(rng), uz(rng)};
            bool a = oracle_inside(input, p), o = oracle_inside(optimized, p);
            inside += a;
            ++points;
            if (a != o) {
                ++point_mismatch;
                note_bad(seed);
            }
        }
        for (const Ray& r : test::random_rays(seed * 13 + 5, input.bounds, kRaysPerTree)) {
            ++rays_total;
            if (!test::same_first_hit(oracle_trace(optimized, r), oracle_trace(input, r))) {
                ++ray_mismatch;
                note_bad(seed);
            }
        }
    });
    std::printf("%llu points (%llu inside), %llu membership mismatches; %llu rays, %llu first-hit mismatches\n",
                (unsigned long long)points.load(), (unsigned long long)inside.load(),
                (unsigned long long)point_mismatch.load(), (unsigned long long)rays_total.load(),
                (unsigned long long)ray_mismatch.load());
    EXPECT_EQ(emptiness, 0u) << "optimizer changed emptiness, first failing seed " << first_bad_seed;
    // Points exactly on a surface have measure zero; random doubles never land there.
    EXPECT_EQ(point_mismatch, 0u) << "first failing seed " << first_bad_seed << ":\n"
                                  << test::to_csg_text(test::random_tree(first_bad_seed));
    EXPECT_EQ(ray_mismatch, 0u) << "first failing seed " << first_bad_seed;
    EXPECT_GT(inside.load(), points.load() / 20);
}

Tree openscad_hole_chain(int holes) {
    // difference() { block; sphere; sphere; ... } as OpenSCAD users write it.
    Tree t;
    Primitive block;
    block.transform = Affine::scaling({100, 10, 10});
    std::vector<uint32_t> children{t.add_leaf(block)};
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < holes; ++i) {
        Primitive hole;
        hole.kind = PrimitiveKind::Sphere;
        hole.input_index = uint32_t(i + 1);
        hole.transform = Affine::translation({100 * u(rng), 10 * u(rng), 10 * u(rng)}) * Affine::scaling({0.8, 0.8, 0.8});
        children.push_back(t.add_leaf(hole));
    }
    t.root = t.add_operation(NodeKind::Difference, children);
    return t;
}

TEST(Optimizer, ThousandHoleChainBecomesLogarithmic) {
    Tree t = openscad_hole_chain(1000);
    optimizer::OptimizeReport report;
    FlatScene s = optimizer::optimize(t, &report);
    EXPECT_EQ(report.height_before, 1000u);
    EXPECT_FALSE(report.fell_back) << report.why;
    std::printf("1000-hole chain: height %u -> %u, SAH %.1f -> %.1f, %llu rotations\n", report.height_before,
                report.height_after, report.sah_before, report.sah_after, (unsigned long long)report.rotations);
    // log2(1001) is about 10; SAH trees over clustered holes are a few levels deeper than perfect.
    EXPECT_LE(report.height_after, 2u * 11u);
    EXPECT_LT(report.sah_after, report.sah_before);
    EXPECT_EQ(s.primitives.size(), 1001u);
    EXPECT_EQ(s.stack_bound, s.height);
}

TEST(Optimizer, KeepsIdsAndProvenance) {
    Tree t = test::random_tree(11);
    FlatScene in = flatten(t), out = optimizer::optimize(t);
    std::multiset<uint32_t> a, b;
    for (const auto& p : in.primitives) a.insert(p.info.y);
    for (const auto& p : out.primitives) b.insert(p.info.y);
    EXPECT_EQ(a, b);
    ASSERT_EQ(out.provenance.size(), out.primitives.size());
    for (size_t i = 0; i < out.primitives.size(); ++i) EXPECT_EQ(out.provenance[i].line, int(out.primitives[i].info.y) + 1);
}

}  // namespace
}  // namespace csgray
