// rotate_extrude of one off-axis circle is read as the exact Torus; every other rotate_extrude
// is left to openscad (or refused without it), so nothing else changes shape silently.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "importers/openscad/csg_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// Without subtree evaluation, so that what the pattern refuses shows as an error.
Status read_text(const std::string& text, Tree& tree) {
    openscad::CsgReadOptions options;
    options.evaluate_subtrees = false;
    return openscad::parse_csg(text, "t.csg", tree, nullptr, options);
}

TEST(TorusPattern, TranslatedCircleSweptAFullTurnIsTheExactTorus) {
    Tree tree;
    const std::string text =
        "multmatrix([[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) {\n"
        "  rotate_extrude(angle = 360, convexity = 2, $fn = 0, $fa = 12, $fs = 2) {\n"
        "    multmatrix([[1,0,0,10],[0,1,0,2],[0,0,1,0],[0,0,0,1]]) { circle(r = 3, $fn = 0, $fa = 12, $fs = 2); }\n"
        "  }\n"
        "}\n"
        "cube(1);\n";
    Status st = read_text(text, tree);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 2u);
    const Primitive& torus = tree.primitives[0];
    EXPECT_EQ(torus.kind, PrimitiveKind::Torus);
    EXPECT_DOUBLE_EQ(torus.torus_minor, 0.3);
    // The ring's centre and a point of its core circle land where OpenSCAD's sweep puts them:
    // the profile's y becomes z, the parent's translation applies last.
    const Vec3 centre = torus.transform.point({0, 0, 0}), core = torus.transform.point({0, 1, 0});
    EXPECT_DOUBLE_EQ(centre.x, 5);
    EXPECT_DOUBLE_EQ(centre.y, 0);
    EXPECT_DOUBLE_EQ(centre.z, 2);
    EXPECT_DOUBLE_EQ(core.x, 5);
    EXPECT_DOUBLE_EQ(core.y, 10);
    EXPECT_DOUBLE_EQ(core.z, 2);
    EXPECT_EQ(torus.where.line, 2);
    EXPECT_EQ(torus.input_index, 0u);
    EXPECT_EQ(tree.primitives[1].input_index, 1u) << "the torus has an id of its own";
}

TEST(TorusPattern, DiameterAndDefaultAngleAreAcceptedLikeOpenScad) {
    Tree tree;
    Status st = read_text("rotate_extrude() multmatrix([[1,0,0,4],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(d = 4);", tree);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 1u);
    EXPECT_EQ(tree.primitives[0].kind, PrimitiveKind::Torus);
    EXPECT_DOUBLE_EQ(tree.primitives[0].torus_minor, 0.5);
}

TEST(TorusPattern, EverythingElseIsRefusedWithoutOpenscadNamingTheLine) {
    const char* cases[] = {
        // half a turn
        "rotate_extrude(angle = 180) multmatrix([[1,0,0,4],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(r = 1);",
        // a spindle torus: the circle crosses the axis
        "rotate_extrude() multmatrix([[1,0,0,1],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(r = 2);",
        // a square profile
        "rotate_extrude() multmatrix([[1,0,0,4],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) square(1);",
        // a scaled circle: an elliptic tube
        "rotate_extrude() multmatrix([[2,0,0,4],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(r = 1);",
        // two circles
        "rotate_extrude() { multmatrix([[1,0,0,4],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(r = 1); circle(r = 1); }",
    };
    for (const char* text : cases) {
        Tree tree;
        Status st = read_text(std::string("cube(1);\n") + text, tree);
        EXPECT_FALSE(st.ok) << text;
        EXPECT_EQ(st.where.line, 2) << text;
        EXPECT_NE(st.message.find("rotate_extrude"), std::string::npos) << st.message;
    }
}

TEST(TorusPattern, FacetedFidelityLeavesTheSweepToOpenscad) {
    Tree tree;
    openscad::CsgReadOptions options;
    options.evaluate_subtrees = false;
    options.fidelity = openscad::Fidelity::Faceted;
    Status st = openscad::parse_csg("rotate_extrude() multmatrix([[1,0,0,4],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(r = 1);",
                                    "t.csg", tree, nullptr, options);
    EXPECT_FALSE(st.ok) << "faceted wants openscad's own facets, which need openscad";
}

}  // namespace
}  // namespace csgray
