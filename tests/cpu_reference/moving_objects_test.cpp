// Objects of a multi-object scene move; the Embree backend rebuilds its top level and must
// agree with the oracle on the same scene with the motion baked into the primitives.
#include <gtest/gtest.h>

#include "core/flatten.h"
#include "core/kernel.h"
#include "core/object_level.h"
#include "cpu_reference/embree_renderer.h"
#include "oracle/oracle_renderer.h"
#include "optimizer/optimize.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using test::several_objects;

TEST(MovingObjects, EmbreeMatchesOracleAfterTheObjectsMove) {
    uint64_t total = 0, mismatches = 0, hits = 0;
    for (uint64_t seed = 1; seed <= 60; ++seed) {
        std::vector<std::vector<uint32_t>> primitives_of;
        Tree tree = several_objects(5, seed, primitives_of);
        FlatScene scene = optimizer::optimize(tree, nullptr, {true});
        ASSERT_EQ(scene.objects.size(), 5u);
        EmbreeRenderer cpu(scene);
        {
            // As loaded, the objects are the scene.
            FlatScene plain = flatten(tree);
            OracleRenderer oracle(plain);
            auto rays = test::random_rays(seed + 9000, plain.bounds, 200);
            std::vector<RayHit> got(rays.size()), want(rays.size());
            TraceStats st;
            EXPECT_TRUE(cpu.trace(rays, got, st).ok);
            EXPECT_TRUE(oracle.trace(rays, want, st).ok);
            for (size_t i = 0; i < rays.size(); ++i)
                EXPECT_TRUE(test::same_first_hit(got[i], want[i])) << "seed " << seed << ": " << test::describe(rays[i], got[i], want[i]);
        }
        // Rotate each object about its own place and shift it a little (they stay apart).
        std::vector<Affine> motion(5);
        Tree baked = tree;
        for (size_t k = 0; k < 5; ++k) {
            double a = 0.3 * double(k + seed);
            Affine rot;
            rot.m = {{{std::cos(a), -std::sin(a), 0, 0}, {std::sin(a), std::cos(a), 0, 0}, {0, 0, 1, 0}}};
            Vec3 c{8.0 * double(k), 0, 0};
            // Rotation, shear and non-uniform scale: normals must go out by the inverse transpose.
            Affine shear_scale;
            shear_scale.m = {{{1.2, 0.3, 0, 0}, {0, 0.8, 0.2, 0}, {0, 0, 1.1, 0}}};
            motion[k] = Affine::translation(c + Vec3{0, 0.5, 0.25}) * rot * shear_scale * Affine::translation(-c);
            for (uint32_t p : primitives_of[k]) baked.primitives[p].transform = motion[k] * baked.primitives[p].transform;
        }
        ASSERT_TRUE(cpu.set_object_transforms(motion).ok);
        FlatScene truth = flatten(baked);
        OracleRenderer oracle(truth);
        auto rays = test::random_rays(seed + 5000, truth.bounds, 400);
        std::vector<RayHit> got(rays.size()), want(rays.size());
        TraceStats st;
        EXPECT_TRUE(cpu.trace(rays, got, st).ok);
        EXPECT_TRUE(oracle.trace(rays, want, st).ok);
        for (size_t i = 0; i < rays.size(); ++i) {
            ++total;
            hits += want[i].hit();
            // The baked copy stores motion * placement rounded to float once; the renderer rounds
            // the placement to float and applies the motion in double. At coordinates up to 40
            // a float ulp is 4e-6, so the two surfaces differ by a few of those.
            if (!test::same_first_hit(got[i], want[i], 1e-4)) {
                ++mismatches;
                ADD_FAILURE() << "seed " << seed << ": " << test::describe(rays[i], got[i], want[i]);
            }
        }
        if (mismatches > 5) break;
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(hits, total / 10);
}

// The same moved scene through the shared kernel's own object level (what the GPU runs).
TEST(MovingObjects, KernelObjectLevelMatchesOracleAfterTheObjectsMove) {
    uint64_t total = 0, mismatches = 0, hits = 0;
    for (uint64_t seed = 1; seed <= 60; ++seed) {
        std::vector<std::vector<uint32_t>> primitives_of;
        Tree tree = several_objects(5, seed, primitives_of);
        FlatScene scene = optimizer::optimize(tree, nullptr, {true});
        std::vector<Affine> motion(5);
        Tree baked = tree;
        for (size_t k = 0; k < 5; ++k) {
            double a = 0.7 * double(k + 2 * seed);
            Affine rot;
            rot.m = {{{1, 0, 0, 0}, {0, std::cos(a), -std::sin(a), 0}, {0, std::sin(a), std::cos(a), 0}}};
            Vec3 c{8.0 * double(k), 0, 0};
            motion[k] = Affine::translation(c + Vec3{0.3, -0.2, 0.1}) * rot * Affine::translation(-c);
            for (uint32_t p : primitives_of[k]) baked.primitives[p].transform = motion[k] * baked.primitives[p].transform;
        }
        ObjectLevel level;
        ASSERT_TRUE(build_object_level(scene, motion, level).ok);
        kernel::TraceContext ctx(scene);
        ctx.view().object_nodes = level.nodes.data();
        ctx.view().objects = level.objects.data();
        FlatScene truth = flatten(baked);
        OracleRenderer oracle(truth);
        auto rays = test::random_rays(seed + 7000, truth.bounds, 400);
        std::vector<RayHit> want(rays.size());
        TraceStats st;
        EXPECT_TRUE(oracle.trace(rays, want, st).ok);
        for (size_t i = 0; i < rays.size(); ++i) {
            kernel::CsgStats ks{};
            const Ray& r = rays[i];
            kernel::CsgHit h = kernel::trace_objects(ctx.view(), {r.origin.x, r.origin.y, r.origin.z},
                                                     {r.direction.x, r.direction.y, r.direction.z}, r.tmin,
                                                     default_iteration_bound(scene), ks);
            RayHit got = to_ray_hit(scene, h);
            ++total;
            hits += want[i].hit();
            // Float-stored object maps against a float-stored baked copy (see above).
            if (!test::same_first_hit(got, want[i], 1e-4)) {
                ++mismatches;
                if (mismatches <= 5) ADD_FAILURE() << "seed " << seed << ": " << test::describe(r, got, want[i]);
            }
        }
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(hits, total / 10);
}

TEST(MovingObjects, ObjectsStayWholeThroughTheOptimizer) {
    std::vector<std::vector<uint32_t>> primitives_of;
    Tree tree = several_objects(4, 3, primitives_of);
    FlatScene scene = optimizer::optimize(tree, nullptr, {true});
    ASSERT_EQ(scene.objects.size(), 4u);
    for (size_t k = 0; k < 4; ++k) {
        // Every leaf under object k's root is one of object k's primitives, and all of them are there.
        std::vector<uint32_t> todo{scene.objects[k].root};
        std::set<uint32_t> ids;
        while (!todo.empty()) {
            const auto& n = scene.nodes[todo.back()];
            todo.pop_back();
            if (n.info.x == CSG_LEAF) ids.insert(scene.primitives[n.info.y].info.y);
            else todo.push_back(n.info.y), todo.push_back(n.info.z);
        }
        std::set<uint32_t> expected;
        for (uint32_t p : primitives_of[k]) expected.insert(tree.primitives[p].input_index);
        // Pruned (empty) parts of an object may be missing, never foreign ones.
        for (uint32_t id : ids) EXPECT_TRUE(expected.count(id)) << "object " << k << " holds id " << id;
    }
}

TEST(MovingObjects, BackendsWithoutMotionSaySo) {
    FlatScene empty;
    OracleRenderer oracle(empty);
    std::vector<Affine> none;
    Status st = oracle.set_object_transforms(none);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("cpu"), std::string::npos);
}

TEST(MovingObjects, BadTransformsAreRefusedAlikeByEveryBackend) {
    std::vector<std::vector<uint32_t>> primitives_of;
    Tree tree = several_objects(3, 1, primitives_of);
    FlatScene scene = optimizer::optimize(tree, nullptr, {true});
    ASSERT_EQ(scene.objects.size(), 3u);
    EmbreeRenderer cpu(scene);
    Affine singular = Affine::scaling({1, 0, 1}), nan = Affine::translation({NAN, 0, 0});
    const std::vector<std::vector<Affine>> bad{{Affine{}, Affine{}}, {Affine{}, singular, Affine{}}, {nan, Affine{}, Affine{}}};
    for (const auto& motion : bad) {
        Status checked = check_object_transforms(scene, motion);
        EXPECT_FALSE(checked.ok);
        Status embree = cpu.set_object_transforms(motion);
        ObjectLevel level;
        Status object_level = build_object_level(scene, motion, level);  // what the GPU uploads
        EXPECT_EQ(embree.message, checked.message);
        EXPECT_EQ(object_level.message, checked.message);
    }
    EXPECT_TRUE(check_object_transforms(scene, std::vector<Affine>(3)).ok);
    FlatScene plain = flatten(tree);  // loaded without objects
    EXPECT_TRUE(check_object_transforms(plain, {}).ok);
    EXPECT_FALSE(check_object_transforms(plain, std::vector<Affine>(1)).ok);
}

TEST(MovingObjects, AMovedBoxIsTheBoxOfItsMovedCorners) {
    Box b{{-1, 0, 2}, {3, 1, 5}};
    EXPECT_EQ(b.corner(0).x, -1);
    EXPECT_EQ(b.corner(7).z, 5);
    EXPECT_EQ(b.corner(2).y, 1);
    Affine quarter;  // a quarter turn about z, then a shift
    quarter.m = {{{0, -1, 0, 10}, {1, 0, 0, 0}, {0, 0, 1, 0}}};
    Box t = transformed(quarter, b);
    EXPECT_DOUBLE_EQ(t.min.x, 9);
    EXPECT_DOUBLE_EQ(t.max.x, 10);
    EXPECT_DOUBLE_EQ(t.min.y, -1);
    EXPECT_DOUBLE_EQ(t.max.y, 3);
    EXPECT_DOUBLE_EQ(t.min.z, 2);
    EXPECT_DOUBLE_EQ(t.max.z, 5);
}

}  // namespace
}  // namespace csgray
