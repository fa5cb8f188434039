// Type-2 rotations (across union and intersection, under a containment proved from bounds) keep
// the solid, fire where the bounds allow and nowhere else; and the optimizer's parallel treelet
// rebuild gives the same tree whatever the number of threads.
#include <gtest/gtest.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cstring>
#include <random>

#include "core/flatten.h"
#include "oracle/oracle.h"
#include "optimizer/optimize.h"
#include "test_helpers.h"

namespace csgray {
namespace {

Primitive sphere_at(Vec3 c, double r, uint32_t id) {
    Primitive p;
    p.kind = PrimitiveKind::Sphere;
    p.transform = Affine::translation(c) * Affine::scaling({r, r, r});
    p.input_index = id;
    return p;
}

Primitive box_at(Vec3 lo, Vec3 size, uint32_t id) {
    Primitive p;
    p.transform = Affine::translation(lo) * Affine::scaling(size);
    p.input_index = id;
    return p;
}

// union() { far_object; difference() { base; holes... } }: positive form T1 ∪ (base ∩ ¬holes),
// whose tall operand is the intersection. With `far`, the object misses every hole.
Tree object_beside_a_difference(int holes, bool far) {
    Tree t;
    uint32_t id = 0;
    uint32_t object = t.add_leaf(box_at(far ? Vec3{50, 0, 0} : Vec3{5, 0, 0}, {4, 4, 4}, id++));
    std::vector<uint32_t> diff{t.add_leaf(box_at({0, 0, 0}, {20, 4, 4}, id++))};
    for (int i = 0; i < holes; ++i) diff.push_back(t.add_leaf(sphere_at({0.5 + 19.0 * i / holes, 2, 4}, 0.3, id++)));
    t.root = t.add_operation(NodeKind::Union, {object, t.add_operation(NodeKind::Difference, diff)});
    return t;
}

// Membership on random points and first hits on random rays, optimized against the input.
struct Mismatches {
    uint64_t points = 0, rays = 0;
};
Mismatches compare(const Tree& tree, const FlatScene& optimized, uint64_t seed, int points, int rays) {
    Mismatches m;
    FlatScene input = flatten(tree);
    if (input.empty() || optimized.empty()) {
        m.points += input.empty() != optimized.empty();
        return m;
    }
    std::mt19937_64 rng(seed);
    Box b = input.bounds;
    Vec3 pad = b.extent() * 0.1;
    std::uniform_real_distribution<double> ux(b.min.x - pad.x, b.max.x + pad.x), uy(b.min.y - pad.y, b.max.y + pad.y),
        uz(b.min.z - pad.z, b.max.z + pad.z);
    for (int i = 0; i < points; ++i) {
        Vec3 p{ux(rng), uy(rng), uz(rng)};
        m.points += oracle_inside(input, p) != oracle_inside(optimized, p);
    }
    for (const Ray& r : test::random_rays(seed * 13 + 5, input.bounds, rays))
        m.rays += !test::same_first_hit(oracle_trace(optimized, r), oracle_trace(input, r));
    return m;
}

TEST(HeightRotations, TypeTwoLiftsTheCuttersOverAnObjectTheyMiss) {
    Tree t = object_beside_a_difference(64, true);
    optimizer::OptimizeReport with, without;
    FlatScene a = optimizer::optimize(t, &with);
    optimizer::OptimizeOptions type1_only;
    type1_only.type2_rotations = false;
    optimizer::optimize(t, &without, {}, type1_only);
    std::printf("object beside a 64-hole difference: height %u with type 2 (%llu of them), %u without\n",
                with.height_after, (unsigned long long)with.rotations_type2, without.height_after);
    EXPECT_GT(with.rotations_type2, 0u);
    EXPECT_EQ(without.rotations_type2, 0u);
    EXPECT_LT(with.height_after, without.height_after);
    Mismatches m = compare(t, a, 3, 20000, 2000);
    EXPECT_EQ(m.points, 0u);
    EXPECT_EQ(m.rays, 0u);
}

TEST(HeightRotations, TypeTwoNeverFiresWhenTheBoundsOverlap) {
    // The object overlaps the base's box and some holes: T1 ⊆ T3 cannot be proved.
    Tree t = object_beside_a_difference(64, false);
    optimizer::OptimizeReport report;
    FlatScene a = optimizer::optimize(t, &report);
    EXPECT_EQ(report.rotations_type2, 0u);
    Mismatches m = compare(t, a, 4, 20000, 2000);
    EXPECT_EQ(m.points, 0u);
    EXPECT_EQ(m.rays, 0u);
}

TEST(HeightRotations, TypeTwoKeepsTheSolidOnRandomTrees) {
    // Spread-out leaves make disjoint bounds (so containments provable) common; bushy n-ary
    // differences give the tall intersections of cutters that type 2 lifts.
    constexpr int kTrees = 1000;
    std::atomic<uint64_t> points_bad = 0, rays_bad = 0, type2 = 0, lowered = 0, first_bad = 0;
    tbb::parallel_for(uint64_t(1), uint64_t(kTrees + 1), [&](uint64_t seed) {
        test::RandomTreeOptions opt;
        opt.min_leaves = 4;
        opt.max_leaves = 60;
        opt.nary_probability = seed % 2 ? 0.7 : 0.3;
        opt.spread = 2.0 + double(seed % 4);
        Tree tree = test::random_tree(seed + 100000, opt);
        optimizer::OptimizeReport with, without;
        FlatScene optimized = optimizer::optimize(tree, &with);
        optimizer::OptimizeOptions type1_only;
        type1_only.type2_rotations = false;
        optimizer::optimize(tree, &without, {}, type1_only);
        type2 += with.rotations_type2;
        lowered += with.height_after < without.height_after;
        Mismatches m = compare(tree, optimized, seed * 7 + 1, 2000, 100);
        points_bad += m.points;
        rays_bad += m.rays;
        if (m.points + m.rays) {
            uint64_t expected = 0;
            first_bad.compare_exchange_strong(expected, seed);
        }
    });
    std::printf("%d random trees: %llu type-2 rotations, height lowered on %llu trees\n", kTrees,
                (unsigned long long)type2.load(), (unsigned long long)lowered.load());
    EXPECT_EQ(points_bad, 0u) << "first failing seed " << first_bad;
    EXPECT_EQ(rays_bad, 0u) << "first failing seed " << first_bad;
    // About one tree in ten gets type-2 rotations with these seeds: enough to exercise them.
    EXPECT_GT(type2.load(), 50u) << "the property test must exercise type 2";
}

// Byte-identical layouts: node boxes, links and primitive order.
bool same_scene(const FlatScene& a, const FlatScene& b) {
    if (a.nodes.size() != b.nodes.size() || a.primitives.size() != b.primitives.size()) return false;
    if (std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(a.nodes[0])) != 0) return false;
    for (size_t i = 0; i < a.primitives.size(); ++i)
        if (a.primitives[i].info.y != b.primitives[i].info.y) return false;
    return a.height == b.height;
}

TEST(TreeletSah, SameTreeWhateverTheThreadCount) {
    // 12,000 small objects under one union: their operands join the root's union treelet, large
    // enough to be split into parallel tasks, and their own treelets are parallel tasks too; the
    // optimized tree is deeper than 8, so height minimisation, the general form and the layout
    // run its subtrees in parallel as well.
    std::vector<std::vector<uint32_t>> primitives_of;
    Tree t = test::several_objects(12000, 5, primitives_of);
    // several_objects lays objects on a line; scatter them so that every axis matters.
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-2000, 2000);
    for (const auto& prims : primitives_of) {
        Affine move = Affine::translation({0, u(rng), u(rng)});
        for (uint32_t p : prims) t.primitives[p].transform = move * t.primitives[p].transform;
    }
    auto run = [&](int threads) {
        tbb::task_arena arena(threads);
        FlatScene s;
        arena.execute([&] { s = optimizer::optimize(t); });
        return s;
    };
    FlatScene one = run(1), two = run(2);
    ASSERT_FALSE(one.empty());
    EXPECT_GT(one.primitives.size(), 24000u);
    EXPECT_TRUE(same_scene(one, two));
    EXPECT_TRUE(same_scene(one, run(2)));
}

}  // namespace
}  // namespace csgray
