// A Minkowski sum below a 3D boolean inside an evaluated subtree: when its parts (one hull per
// triangle of the non-convex child, plus that child moved) would be more than the boolean takes
// in-process, the subtree is openscad's before any hull is made and before CGAL runs; a smaller
// one is still evaluated.
#include <gtest/gtest.h>

#include <string>

#include "ground_truth/mesh_boolean.h"
#include "importers/openscad/subtree.h"
#include "importers/openscad/subtree_eval.h"

using namespace csgray;
using namespace csgray::openscad;

namespace {

struct Outcome {
    Status status;
    bool handled = false;
    std::string unsupported;
    int booleans = 0;  // calls of the mesh boolean
    EvaluatedSubtree result;
};

Outcome evaluate(const std::string& text) {
    Outcome o;
    const std::string file = "m.csg";
    Subtree tree;
    o.status = parse_subtree(text, file, TextOrigin{1, 1}, 64, Limits{}, tree);
    if (!o.status.ok) return o;
    ReadContext diag{file, nullptr, Limits{}};
    InProcessContext ctx{diag, "", [&o](NodeKind op, const std::vector<std::vector<TriangleMesh>>& children, TriangleMesh& out) {
                             ++o.booleans;
                             return ground_truth::mesh_boolean(op, children, out);
                         }};
    o.status = evaluate_in_process(tree, ctx, o.result, o.handled, o.unsupported);
    return o;
}

// A ring: the extrusion of a 40-gon with a square hole, 160 side triangles and two caps; not convex.
const char* kRing =
    "linear_extrude(height = 5, center = false, convexity = 1, scale = [1, 1], $fn = 40, $fa = 12, $fs = 2) { "
    "difference() { circle(r = 10, $fn = 40, $fa = 12, $fs = 2); square(size = [4, 4], center = true); } }";
const char* kBall = "sphere(r = 1, $fn = 6, $fa = 12, $fs = 2);";

TEST(MinkowskiHandoff, ASumTooLargeForTheBooleanAboveGoesToOpenscadFirst) {
    const std::string text = std::string("minkowski(convexity = 0) { difference() { cube(size = [60, 60, 60], center = true); "
                                         "minkowski(convexity = 0) { ") +
                             kRing + " " + kBall + " } } " + kBall + " }";
    const Outcome o = evaluate(text);
    ASSERT_TRUE(o.status.ok) << o.status.to_string();
    EXPECT_FALSE(o.handled);
    EXPECT_NE(o.unsupported.find("'minkowski'"), std::string::npos) << o.unsupported;
    EXPECT_NE(o.unsupported.find("parts, for the 3D difference at 1:"), std::string::npos) << o.unsupported;
    EXPECT_EQ(o.booleans, 0);  // refused before CGAL was asked for anything
}

TEST(MinkowskiHandoff, ASumTheBooleanTakesIsStillEvaluated) {
    // A rounded box (one hull) cut by a cube: one corefinement, in-process.
    const std::string text = std::string("hull() { difference() { minkowski(convexity = 0) { cube(size = [4, 4, 4], center = true); ") +
                             kBall + " } cube(size = [2, 2, 10], center = false); } }";
    const Outcome o = evaluate(text);
    ASSERT_TRUE(o.status.ok) << o.status.to_string();
    EXPECT_TRUE(o.handled) << o.unsupported;
    EXPECT_EQ(o.booleans, 1);
    EXPECT_EQ(o.result.kind, EvaluatedSubtree::Kind::Solid);
}

}  // namespace
