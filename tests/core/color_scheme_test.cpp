// OpenSCAD's scheme files as csgray reads them, and the per-primitive cut flag flatten sets.
#include <gtest/gtest.h>

#include "core/color_scheme.h"
#include "core/flatten.h"
#include "optimizer/optimize.h"
#include "test_helpers.h"

namespace csgray {
namespace {

TEST(ColorScheme, ParsesOpenScadsFileFormat) {
    // The layout of OpenSCAD's color-schemes/render/*.json.
    const char* text = R"({ "name" : "Test Scheme", "index" : 1, "show-in-gui" : true,
      "colors" : { "background" : "#1d1f21", "opencsg-face-front" : "#81A2BE", "opencsg-face-back" : "#de935f",
                   "cgal-face-front" : "#8abeb7", "cgal-face-back" : "#f0c674" } })";
    ColorScheme s;
    Status st = parse_color_scheme(text, "t.json", s);
    ASSERT_TRUE(st.ok) << st.message;
    EXPECT_EQ(s.name, "Test Scheme");
    EXPECT_EQ(s.background.r, 0x1d);
    EXPECT_EQ(s.base.g, 0xa2);  // upper-case hex too
    EXPECT_EQ(s.cut.r, 0xde);
    EXPECT_EQ(s.cgal_face_back.b, 0x74);
    EXPECT_EQ(s.crosshair.r, cornfield_scheme().crosshair.r);  // missing keys keep Cornfield's
}

TEST(ColorScheme, BadFilesAreErrorsNamingTheFile) {
    ColorScheme s;
    for (const char* text : {"", "[]", R"({"colors": {}})", R"({"name": "x"})", R"({"name": "x", "colors": {"background": "red"}})",
                             R"({"name": "x", "colors": {"background": "#12345"}})"}) {
        Status st = parse_color_scheme(text, "bad.json", s);
        EXPECT_FALSE(st.ok) << text;
        EXPECT_EQ(st.where.file, "bad.json") << text;
    }
}

TEST(ColorScheme, UnknownNameListsTheKnownOnes) {
    test::TempDir dir;
    test::write_file(dir.file("a.json"), R"({"name": "Alpha", "colors": {"background": "#000000"}})");
    test::write_file(dir.file("broken.json"), "{");
    ColorScheme s;
    ASSERT_TRUE(find_color_scheme("Alpha", s, dir.path()).ok);
    EXPECT_EQ(s.background.r, 0);
    ASSERT_TRUE(find_color_scheme("Cornfield", s, dir.path()).ok);  // built in, no file
    Status st = find_color_scheme("alpha", s, dir.path());  // exact names, as openscad takes them
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("'Alpha'"), std::string::npos) << st.message;
    EXPECT_NE(st.message.find("'Cornfield'"), std::string::npos) << st.message;
    EXPECT_EQ(installed_color_schemes(dir.file("missing")).size(), 1u);  // Cornfield alone
}

// difference(A, difference(B, C), intersection(D, difference(E, F))), counted by hand: A kept (0),
// B subtracted (1), C subtracted from a subtracted B (0), D and E in a subtracted intersection
// (1), F subtracted from E there (0).
TEST(CutFlag, IsTheParityOfSubtractionsOnThePath) {
    Tree t;
    auto leaf = [&](double x) {
        Primitive p;
        p.transform = Affine::translation({x, 0, 0});
        p.input_index = uint32_t(t.primitives.size());
        return t.add_leaf(p);
    };
    uint32_t a = leaf(0), b = leaf(0.5), c = leaf(0.6), d = leaf(0.2), e = leaf(0.3), f = leaf(0.4);
    uint32_t inner = t.add_operation(NodeKind::Difference, {b, c});
    uint32_t ef = t.add_operation(NodeKind::Difference, {e, f});
    uint32_t both = t.add_operation(NodeKind::Intersection, {d, ef});
    t.root = t.add_operation(NodeKind::Difference, {a, inner, both});
    const bool expected[6] = {false, true, false, true, true, false};
    // The optimizer rewrites the binary form (no differences left in its positive form); the flag
    // comes from the tree as written either way.
    for (bool optimized : {false, true}) {
        FlatScene scene = optimized ? optimizer::optimize(t) : flatten(t);
        ASSERT_EQ(scene.primitives.size(), 6u);
        for (const kernel::CsgPrimitive& p : scene.primitives)
            EXPECT_EQ((p.info.z & CSG_PRIM_FLAG_CUT) != 0, expected[p.info.y]) << "primitive " << p.info.y;
    }
}

}  // namespace
}  // namespace csgray
