// The Embree backend: the root-union split, the inside path, threads.
#include <gtest/gtest.h>

#include "core/flatten.h"
#include "cpu_reference/embree_renderer.h"
#include "oracle/oracle_renderer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

Tree spheres_in_a_row(int n) {
    Tree t;
    std::vector<uint32_t> leaves;
    for (int i = 0; i < n; ++i) {
        Primitive p;
        p.kind = PrimitiveKind::Sphere;
        p.input_index = uint32_t(i);
        p.transform = Affine::translation({3.0 * i, 0, 0});
        leaves.push_back(t.add_leaf(p));
    }
    t.root = t.add_operation(NodeKind::Union, leaves);
    return t;
}

TEST(EmbreeRenderer, RootUnionOperandsBecomeSeparatePrimitives) {
    FlatScene s = flatten(spheres_in_a_row(5));
    EmbreeRenderer r(s);
    EXPECT_EQ(r.outside_roots().size(), 5u);
    // From outside along the row: the first sphere; from inside the root box: still exact.
    std::vector<Ray> rays{{{-5, 0, 0}, {1, 0, 0}}, {{1.5, 0, 0}, {1, 0, 0}}, {{6, 0, 0}, {-1, 0, 0}}, {{6, 5, 0}, {0, -1, 0}}};
    std::vector<RayHit> hits(rays.size());
    TraceStats stats;
    EXPECT_TRUE(r.trace(rays, hits, stats).ok);
    EXPECT_NEAR(hits[0].t, 4.0, 1e-9);
    EXPECT_EQ(hits[0].id, 0);
    EXPECT_NEAR(hits[1].t, 0.5, 1e-9);
    EXPECT_EQ(hits[1].id, 1);
    EXPECT_NEAR(hits[2].t, 1.0, 1e-9);  // starts inside sphere 2 at its center: exits at r = 1
    EXPECT_EQ(hits[2].id, 2);
    EXPECT_GT(dot(hits[2].normal, Vec3{-1, 0, 0}), 0.999);
    EXPECT_NEAR(hits[3].t, 4.0, 1e-9);
    EXPECT_EQ(stats.rays, 4u);
}

TEST(EmbreeRenderer, ThreadCountDoesNotChangeTheResult) {
    Tree t = test::random_tree(77);
    FlatScene s = flatten(t);
    auto rays = test::random_rays(78, s.bounds, 4000);
    std::vector<RayHit> one(rays.size()), many(rays.size());
    TraceStats st;
    EXPECT_TRUE(EmbreeRenderer(s, {1, 0}).trace(rays, one, st).ok);
    EXPECT_TRUE(EmbreeRenderer(s, {0, 0}).trace(rays, many, st).ok);
    for (size_t i = 0; i < rays.size(); ++i) {
        EXPECT_EQ(one[i].t, many[i].t);
        EXPECT_EQ(one[i].id, many[i].id);
    }
}

// A root that is no union is one Embree primitive, traced without Embree's BVH: its hits from
// outside, through a cut, from inside, and its misses are still the solid's (analytic values).
TEST(EmbreeRenderer, OnePrimitiveSceneTracedDirectlyKeepsItsHits) {
    Tree t;
    Primitive block;
    block.kind = PrimitiveKind::Box;
    block.transform = Affine::scaling({4, 4, 4});  // [0,4]^3
    block.input_index = 0;
    Primitive hole;
    hole.kind = PrimitiveKind::Sphere;
    hole.transform = Affine::translation({2, 2, 4});  // a unit dent in the top face
    hole.input_index = 1;
    t.root = t.add_operation(NodeKind::Difference, {t.add_leaf(block), t.add_leaf(hole)});
    FlatScene s = flatten(t);
    EmbreeRenderer r(s);
    ASSERT_EQ(r.outside_roots().size(), 1u);
    std::vector<Ray> rays{{{-1, 2, 2}, {1, 0, 0}},          // the block's x = 0 face
                          {{2, 2, 10}, {0, 0, -1}},         // down the dent to its bottom, z = 3
                          {{10, 10, 10}, {1, 0, 0}},        // past the root box
                          {{-1, 5, 2}, {1, 0, 0}},          // beside the block
                          {{2, 2, 2}, {1, 0, 0}},           // from inside: the exit at x = 4
                          {{-1, 2, 2}, {1, 0, 0}, 2.0}};    // tmin inside the block: the exit
    std::vector<RayHit> hits(rays.size());
    TraceStats stats;
    ASSERT_TRUE(r.trace(rays, hits, stats).ok);
    EXPECT_NEAR(hits[0].t, 1.0, 1e-9);
    EXPECT_EQ(hits[0].id, 0);
    EXPECT_GT(dot(hits[0].normal, Vec3{-1, 0, 0}), 0.999);
    EXPECT_NEAR(hits[1].t, 7.0, 1e-9);
    EXPECT_EQ(hits[1].id, 1);
    EXPECT_GT(dot(hits[1].normal, Vec3{0, 0, 1}), 0.999);  // the cut face looks into the dent
    EXPECT_FALSE(hits[2].hit());
    EXPECT_EQ(hits[2].id, -1);
    EXPECT_FALSE(hits[3].hit());
    EXPECT_NEAR(hits[4].t, 2.0, 1e-9);
    EXPECT_EQ(hits[4].id, 0);
    EXPECT_NEAR(hits[5].t, 5.0, 1e-9);
    EXPECT_EQ(hits[5].id, 0);
    EXPECT_EQ(stats.rays, rays.size());
}

TEST(EmbreeRenderer, EmptySceneMissesEverything) {
    FlatScene empty;
    EmbreeRenderer r(empty);
    std::vector<Ray> rays{{{0, 0, 0}, {1, 0, 0}}};
    std::vector<RayHit> hits(1);
    TraceStats st;
    EXPECT_TRUE(r.trace(rays, hits, st).ok);
    EXPECT_FALSE(hits[0].hit());
    EXPECT_EQ(hits[0].id, -1);
}

}  // namespace
}  // namespace csgray
