// The shared kernel on its own: Table 1 as transcribed, primitive intersections with known
// answers, and re-shooting from a returned t.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "core/flatten.h"
#include "core/kernel.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using kernel::uint;

// Table 1 as printed in shared/paper/NOTES.md, parsed from the markdown: the code's copy must
// equal the document's, cell by cell.
TEST(CsgTable, MatchesTheCleanedUpTableInTheNotes) {
    std::ifstream in(test::source_path("../shared/paper/NOTES.md"));
    if (!in) GTEST_SKIP() << "shared/paper/NOTES.md is not beside the checkout";
    const std::map<std::string, uint> bits{{"RetL", CSG_RET_L},           {"RetLIfCloser", CSG_RET_L_IF_CLOSER},
                                           {"RetR", CSG_RET_R},           {"RetRIfCloser", CSG_RET_R_IF_CLOSER},
                                           {"FlipR", CSG_FLIP_R},         {"LoopL", CSG_LOOP_L},
                                           {"LoopLIfCloser", CSG_LOOP_L_IF_CLOSER}, {"LoopR", CSG_LOOP_R},
                                           {"LoopRIfCloser", CSG_LOOP_R_IF_CLOSER}, {"Miss", 0u}};
    const std::map<std::string, uint> ops{{"Union", CSG_UNION}, {"Intersection", CSG_INTERSECTION}, {"Difference", CSG_DIFFERENCE}};
    const std::map<std::string, uint> rows{{"Enter L", CSG_ENTER}, {"Exit L", CSG_EXIT}, {"Miss L", CSG_MISS}};
    std::string line;
    int op = -1, cells = 0;
    while (std::getline(in, line)) {
        for (const auto& [name, code] : ops)
            if (line.rfind(name + " (", 0) == 0) op = int(code);
        if (op < 0 || line.empty() || line[0] != '|') continue;
        std::vector<std::string> cols;
        std::stringstream ss(line.substr(1));
        std::string col;
        while (std::getline(ss, col, '|')) {
            size_t a = col.find_first_not_of(' '), b = col.find_last_not_of(' ');
            cols.push_back(a == std::string::npos ? "" : col.substr(a, b - a + 1));
        }
        auto row = rows.find(cols[0]);
        if (row == rows.end()) continue;
        ASSERT_EQ(cols.size(), 4u) << line;
        for (uint r = 0; r < 3; ++r) {
            uint expected = 0;
            std::stringstream actions(cols[1 + r]);
            std::string a;
            while (std::getline(actions, a, ',')) {
                a.erase(0, a.find_first_not_of(' '));
                ASSERT_TRUE(bits.count(a)) << "unknown action '" << a << "' in: " << line;
                expected |= bits.at(a);
            }
            EXPECT_EQ(kernel::actions(uint(op), row->second, r), expected) << line << " column " << r;
            ++cells;
        }
    }
    EXPECT_EQ(cells, 27);
}

kernel::CsgHit hit_at(double t, bool enter) {
    kernel::CsgHit h;
    h.t = t;
    h.n = kernel::vec3(0.0);
    h.leaf = 0;
    h.enter = enter ? 1u : 0u;
    return h;
}

TEST(CsgTable, TiesPreferTheLeftChild) {
    // Union of two entries at the same t returns the left one.
    EXPECT_EQ(kernel::decide(CSG_UNION, hit_at(1, true), hit_at(1, true)), CSG_DO_RET_L);
    // An intersection entering both at once is entered where the second one is: the right.
    EXPECT_EQ(kernel::decide(CSG_INTERSECTION, hit_at(1, true), hit_at(1, true)), CSG_DO_RET_R);
    // Strictly closer right wins.
    EXPECT_EQ(kernel::decide(CSG_UNION, hit_at(2, true), hit_at(1, true)), CSG_DO_RET_R);
}

// Within the tolerance two crossings are one event, decided by membership on its two sides and
// by the order the crossings would change it in (independent math: the booleans by hand).
TEST(CsgTable, CrossingsWithinTheToleranceAreOneEvent) {
    const double tie = 1e-6;
    // A flush cutter entered just before (or after) the base: no surface, the cutter advances.
    EXPECT_EQ(kernel::decide(CSG_DIFFERENCE, hit_at(1, true), hit_at(1 - 5e-7, true), tie), CSG_DO_LOOP_R);
    EXPECT_EQ(kernel::decide(CSG_DIFFERENCE, hit_at(1, true), hit_at(1 + 5e-7, true), tie), CSG_DO_LOOP_R);
    // Without the tolerance the earlier cutter entry is judged alone (outside the base: loop it)
    // and the base's entry later is a surface: the membrane the tolerance removes.
    EXPECT_EQ(kernel::decide(CSG_DIFFERENCE, hit_at(1, true), hit_at(1 + 5e-7, true), 0), CSG_DO_RET_L);
    // Leaving a cutter as the base is entered: a surface, at the later crossing.
    EXPECT_EQ(kernel::decide(CSG_DIFFERENCE, hit_at(1, true), hit_at(1 - 5e-7, false), tie), CSG_DO_RET_L);
    EXPECT_EQ(kernel::decide(CSG_DIFFERENCE, hit_at(1, true), hit_at(1 + 5e-7, false), tie), CSG_DO_RET_R);
    // Abutting union solids, one left as the other is entered: no surface, the entered advances.
    EXPECT_EQ(kernel::decide(CSG_UNION, hit_at(1, false), hit_at(1 + 5e-7, true), tie), CSG_DO_LOOP_R);
    EXPECT_EQ(kernel::decide(CSG_UNION, hit_at(1 + 5e-7, true), hit_at(1, false), tie), CSG_DO_LOOP_L);
    // A union entering both: the earlier; leaving both: the later.
    EXPECT_EQ(kernel::decide(CSG_UNION, hit_at(1 + 5e-7, true), hit_at(1, true), tie), CSG_DO_RET_R);
    EXPECT_EQ(kernel::decide(CSG_UNION, hit_at(1 + 5e-7, false), hit_at(1, false), tie), CSG_DO_RET_L);
    // A shared face of intersection operands stays: entering both is a surface at the later.
    EXPECT_EQ(kernel::decide(CSG_INTERSECTION, hit_at(1 + 5e-7, true), hit_at(1, true), tie), CSG_DO_RET_L);
    EXPECT_EQ(kernel::decide(CSG_INTERSECTION, hit_at(1 + 5e-7, false), hit_at(1, false), tie), CSG_DO_RET_R);
    // Farther apart than the tolerance: Table 1 as before.
    EXPECT_EQ(kernel::decide(CSG_DIFFERENCE, hit_at(1, true), hit_at(1 + 2e-6, true), tie), CSG_DO_RET_L);
}

// The traversal negates every right hit a difference returns (csg_flips_right): true of the
// table, where every Difference cell holding RetR holds FlipR, and no other operation's does.
TEST(CsgTable, FlipRIsExactlyTheDifferencesRetR) {
    for (uint op : {CSG_UNION, CSG_INTERSECTION, CSG_DIFFERENCE})
        for (uint l = 0; l < 3; ++l)
            for (uint r = 0; r < 3; ++r) {
                uint a = kernel::actions(op, l, r);
                if (a & (CSG_RET_R | CSG_RET_R_IF_CLOSER))
                    EXPECT_EQ((a & CSG_FLIP_R) != 0, op == CSG_DIFFERENCE) << op << " " << l << " " << r;
                else
                    EXPECT_EQ(a & CSG_FLIP_R, 0u) << op << " " << l << " " << r;
            }
}

struct OnePrimitive {
    FlatScene scene;
    explicit OnePrimitive(Primitive p, Tree base = {}) {
        base.root = base.add_leaf(std::move(p));
        scene = flatten(base);
    }
    kernel::CsgHit shoot(Vec3 o, Vec3 d, double tmin = 0) {
        kernel::TraceContext ctx(scene);
        return kernel::intersect_primitive(ctx.view(), 0, {o.x, o.y, o.z}, {d.x, d.y, d.z}, tmin);
    }
};

TEST(Primitive, SphereEntersThenExitsAndReshootingAdvances) {
    Primitive p;
    p.kind = PrimitiveKind::Sphere;
    p.transform = Affine::translation({0, 0, 3}) * Affine::scaling({2, 2, 2});
    OnePrimitive one(p);
    kernel::CsgHit h = one.shoot({0, 0, -4}, {0, 0, 1});
    ASSERT_NE(h.leaf, CSG_NONE);
    EXPECT_NEAR(h.t, 5.0, 1e-6);
    EXPECT_EQ(h.enter, 1u);
    EXPECT_LT(h.n.z, 0);
    kernel::CsgHit h2 = one.shoot({0, 0, -4}, {0, 0, 1}, h.t);
    ASSERT_NE(h2.leaf, CSG_NONE);
    EXPECT_NEAR(h2.t, 9.0, 1e-6);
    EXPECT_EQ(h2.enter, 0u);
    EXPECT_EQ(one.shoot({0, 0, -4}, {0, 0, 1}, h2.t).leaf, CSG_NONE);
}

TEST(Primitive, NonUniformScaleGivesWorldTAndOutwardNormal) {
    Primitive p;
    p.kind = PrimitiveKind::Sphere;
    p.transform = Affine::scaling({4, 1, 1});  // an ellipsoid with semi-axes 4, 1, 1
    OnePrimitive one(p);
    // Aim at the point (2, sqrt(3)/2, 0) on the surface from straight above the x axis.
    Vec3 target{2, std::sqrt(0.75), 0};
    Vec3 o{2, 5, 0};
    kernel::CsgHit h = one.shoot(o, {0, -1, 0});
    ASSERT_NE(h.leaf, CSG_NONE);
    EXPECT_NEAR(h.t, 5 - target.y, 1e-6);
    // Gradient of x^2/16 + y^2 is (x/8, 2y, 0).
    Vec3 n = normalize(Vec3{h.n.x, h.n.y, h.n.z});
    Vec3 expected = normalize(Vec3{target.x / 8, 2 * target.y, 0});
    EXPECT_NEAR(dot(n, expected), 1.0, 1e-6);
}

TEST(Primitive, ConeWithApexAndSteepRays) {
    Primitive p;
    p.kind = PrimitiveKind::Cone;
    p.cone_r0 = 1;
    p.cone_r1 = 0;  // apex at z = 1
    OnePrimitive one(p);
    // Down the axis from above: enters at the apex, leaves through the base.
    kernel::CsgHit h = one.shoot({0, 0, 3}, {0, 0, -1});
    ASSERT_NE(h.leaf, CSG_NONE);
    EXPECT_NEAR(h.t, 2.0, 1e-6);
    EXPECT_NEAR(one.shoot({0, 0, 3}, {0, 0, -1}, h.t).t, 3.0, 1e-6);
    // Horizontally at z = 0.5 the radius is 0.5.
    kernel::CsgHit s = one.shoot({-3, 0, 0.5}, {1, 0, 0});
    EXPECT_NEAR(s.t, 2.5, 1e-6);
    EXPECT_NEAR(one.shoot({-3, 0, 0.5}, {1, 0, 0}, s.t).t, 3.5, 1e-6);
    // A ray steeper than the cone's side through the other nappe's region above the apex misses.
    EXPECT_EQ(one.shoot({0.2, 0, 5}, {0, 0, 1}).leaf, CSG_NONE);
    // Through the side below the apex and out the base: (0.25, 0, z) is inside for z < 0.75.
    kernel::CsgHit v = one.shoot({0.25, 0, 2}, {0, 0, -1});
    EXPECT_NEAR(v.t, 1.25, 1e-6);
    EXPECT_EQ(v.enter, 1u);
}

TEST(Primitive, BoxFromInsideExits) {
    Primitive p;
    p.kind = PrimitiveKind::Box;
    p.transform = Affine::scaling({2, 3, 4});
    OnePrimitive one(p);
    kernel::CsgHit h = one.shoot({1, 1, 1}, {0, 1, 0});
    EXPECT_NEAR(h.t, 2.0, 1e-6);  // the stored float inverse of scale 3 is not exact
    EXPECT_EQ(h.enter, 0u);
    EXPECT_GT(h.n.y, 0);
}

TEST(Primitive, MeshCubeMatchesBox) {
    Tree tree;
    TriangleMesh cube;
    for (int i = 0; i < 8; ++i) cube.vertices.push_back(kUnitBox.corner(i));
    // Two outward counter-clockwise triangles per face.
    cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    tree.meshes.push_back(cube);
    Primitive mesh;
    mesh.kind = PrimitiveKind::Mesh;
    mesh.shape = 0;
    OnePrimitive m(mesh, tree);
    Primitive box;
    OnePrimitive b(box);
    auto rays = test::random_rays(5, Box{{0, 0, 0}, {1, 1, 1}}, 500);
    for (const Ray& r : rays) {
        kernel::CsgHit hm = m.shoot(r.origin, r.direction), hb = b.shoot(r.origin, r.direction);
        ASSERT_EQ(hm.leaf == CSG_NONE, hb.leaf == CSG_NONE);
        if (hm.leaf == CSG_NONE) continue;
        EXPECT_NEAR(hm.t, hb.t, 1e-6);
        EXPECT_EQ(hm.enter, hb.enter);
    }
}

TEST(Traversal, DeepChainNeedsItsHeightInFramesAndNoMore) {
    // difference(difference(...(box, s1)...), sN): a left-deep chain of N operations.
    Tree tree;
    Primitive base;
    base.transform = Affine::translation({-50, -1, -1}) * Affine::scaling({100, 2, 2});
    uint32_t acc = tree.add_leaf(base);
    const int n = 200;
    for (int i = 0; i < n; ++i) {
        Primitive hole;
        hole.kind = PrimitiveKind::Sphere;
        hole.input_index = uint32_t(i + 1);
        hole.transform = Affine::translation({-49.5 + i * 0.5, 0, 0}) * Affine::scaling({0.2, 0.2, 0.2});
        acc = tree.add_operation(NodeKind::Difference, {acc, tree.add_leaf(hole)});
    }
    tree.root = acc;
    FlatScene scene = flatten(tree);
    EXPECT_EQ(scene.height, uint32_t(n));
    kernel::TraceContext ctx(scene);
    kernel::CsgStats st{};
    // Along the axis from the left: the base's face at x = -50 is solid (first hole starts at -49.7).
    kernel::CsgHit h = kernel::trace(ctx.view(), {-60, 0, 0}, {1, 0, 0}, 0, 0, 1u << 30, st);
    EXPECT_NEAR(h.t, 10.0, 1e-5);  // float-stored inverse of a scale of 100
    // The ray walks the whole chain down to the base box: every frame of the bound is used.
    EXPECT_EQ(st.max_depth, scene.stack_bound);
    EXPECT_EQ(st.aborted, 0u);
}

TEST(Traversal, IterationBoundStopsTheRay) {
    // A union of 30 spheres: never pruned, and every ray through the middle descends.
    Tree tree;
    std::vector<uint32_t> leaves;
    for (int i = 0; i < 30; ++i) {
        Primitive p;
        p.kind = PrimitiveKind::Sphere;
        p.transform = Affine::translation({double(i), 0, 0});
        leaves.push_back(tree.add_leaf(p));
    }
    tree.root = tree.add_operation(NodeKind::Union, leaves);
    FlatScene scene = flatten(tree);
    ASSERT_FALSE(scene.empty());
    kernel::TraceContext ctx(scene);
    kernel::CsgStats st{};
    Vec3 c = scene.bounds.center();
    kernel::trace(ctx.view(), {c.x - 100, c.y, c.z}, {1, 0, 0}, 0, 0, 3, st);
    EXPECT_EQ(st.aborted, 1u);
    EXPECT_EQ(st.iterations, 4u);
}

}  // namespace
}  // namespace csgray
