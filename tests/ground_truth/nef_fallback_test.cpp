// Where corefinement refuses a boolean (its result is not a 2-manifold: unit cubes touching along
// an edge), the evaluation does it with CGAL's Nef polyhedra and goes on, as OpenSCAD does, with
// a warning naming the operand; the solid is a mesh again once a later boolean covers the edge.
// Expected volumes are box arithmetic (inclusion-exclusion), not the code under test.
#include <gtest/gtest.h>

#include <set>

#include "ground_truth/ground_truth.h"
#include "ground_truth_support.h"

namespace csgray {
namespace {

Affine box(Vec3 lo, Vec3 size) {
    Affine a;
    a.m = {{{size.x, 0, 0, lo.x}, {0, size.y, 0, lo.y}, {0, 0, size.z, lo.z}}};
    return a;
}

ground_truth::EvaluateOptions plain(bool flatten) {
    ground_truth::EvaluateOptions o;
    o.use_cache = false;
    // Unflattened, (A + B) + C meets the edge-touching union A + B before C covers the edge.
    o.levers.flatten_unions = flatten;
    return o;
}

bool warns_nef(const ground_truth::EvaluatedMesh& m, const std::string& leaf) {
    for (const Diagnostic& d : m.warnings)
        if (d.message.find("Nef") != std::string::npos && d.where.object == leaf) return true;
    return false;
}

// A = [0,1]^3 and B = [1,2]x[1,2]x[0,1] share only the edge x = y = 1.
Tree edge_touching(NodeKind outer, const Affine& third) {
    Tree t;
    const uint32_t a = t.add_leaf(test::make_leaf(PrimitiveKind::Box, box({0, 0, 0}, {1, 1, 1}), 0));
    const uint32_t b = t.add_leaf(test::make_leaf(PrimitiveKind::Box, box({1, 1, 0}, {1, 1, 1}), 1));
    const uint32_t ab = t.add_operation(NodeKind::Union, {a, b});
    const uint32_t c = t.add_leaf(test::make_leaf(PrimitiveKind::Box, third, 2));
    t.root = t.add_operation(outer, {ab, c});
    return t;
}

// `t` evaluates to a closed mesh of `volume` (as reported and as summed from its triangles) after
// a boolean done with Nef polyhedra warned at leaf1; faces keep their leaves through the Nef
// polyhedron, so every leaf shows on the surface.
void expect_closed_after_nef(const Tree& t, bool flatten, double volume) {
    ground_truth::EvaluatedMesh m;
    const Status st = ground_truth::evaluate(t, plain(flatten), m);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_NEAR(m.volume, volume, 1e-12);
    EXPECT_NEAR(test::mesh_volume(m.mesh), volume, 1e-12);
    EXPECT_TRUE(test::closed_and_oriented(m.mesh));
    EXPECT_TRUE(warns_nef(m, "leaf1")) << (m.warnings.empty() ? "no warning" : m.warnings[0].message);
    ASSERT_EQ(m.face_leaf.size(), m.mesh.triangles.size());
    const std::set<int32_t> leaves(m.face_leaf.begin(), m.face_leaf.end());
    EXPECT_EQ(leaves, (std::set<int32_t>{0, 1, 2}));
}

TEST(NefFallback, EdgeTouchingUnionCoveredLaterIsAClosedMesh) {
    // C = [0.5,1.5]^2 x [0,1] covers the edge: 1 + 1 + 1 - 0.25 - 0.25.
    expect_closed_after_nef(edge_touching(NodeKind::Union, box({0.5, 0.5, 0}, {1, 1, 1})), false, 2.5);
}

TEST(NefFallback, DifferenceOfANefOperandComesBackAsAMesh) {
    // (A + B) - C, C through the whole height: the cut removes the shared edge, 2 - 0.25 - 0.25;
    // C's faces line the cut.
    expect_closed_after_nef(edge_touching(NodeKind::Difference, box({0.5, 0.5, -0.5}, {1, 1, 2})), true, 1.5);
}

TEST(NefFallback, FlattenedUnionMeetsTheCoveringOperandFirst) {
    // C + (A + B), example022's order (the cubes before the touching cylinders). Flattened, the
    // union takes C, A, B at once: A merges with C, then B with A + C, a manifold union each
    // time, so corefinement never refuses (no Nef, no warning); unflattened, A + B comes first
    // and needs the fallback. The same solid either way.
    for (bool flatten : {true, false}) {
        Tree t;
        const uint32_t c = t.add_leaf(test::make_leaf(PrimitiveKind::Box, box({0.5, 0.5, 0}, {1, 1, 1}), 2));
        const uint32_t a = t.add_leaf(test::make_leaf(PrimitiveKind::Box, box({0, 0, 0}, {1, 1, 1}), 0));
        const uint32_t b = t.add_leaf(test::make_leaf(PrimitiveKind::Box, box({1, 1, 0}, {1, 1, 1}), 1));
        t.root = t.add_operation(NodeKind::Union, {c, t.add_operation(NodeKind::Union, {a, b})});
        ground_truth::EvaluatedMesh m;
        ASSERT_TRUE(ground_truth::evaluate(t, plain(flatten), m).ok) << flatten;
        EXPECT_NEAR(m.volume, 2.5, 1e-12) << flatten;
        EXPECT_TRUE(test::closed_and_oriented(m.mesh)) << flatten;
        EXPECT_EQ(warns_nef(m, "leaf1"), !flatten);
    }
}

TEST(NefFallback, EdgeTouchingResultStaysAnErrorNamingTheOperand) {
    // Nothing covers the edge: no triangle mesh can hold the result.
    Tree t;
    const uint32_t a = t.add_leaf(test::make_leaf(PrimitiveKind::Box, box({0, 0, 0}, {1, 1, 1}), 0));
    const uint32_t b = t.add_leaf(test::make_leaf(PrimitiveKind::Box, box({1, 1, 0}, {1, 1, 1}), 1));
    t.root = t.add_operation(NodeKind::Union, {a, b});
    ground_truth::EvaluatedMesh m;
    const Status st = ground_truth::evaluate(t, plain(true), m);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("2-manifold"), std::string::npos) << st.message;
    EXPECT_EQ(st.where.object, "leaf1") << st.to_string();
}

}  // namespace
}  // namespace csgray
