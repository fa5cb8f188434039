// `#` and `%` through the real binary: render draws them, while convert, the exact mesh and
// compare see only the model (a `%` object is no part of it; a `#` one is an ordinary part).
#include <gtest/gtest.h>

#include <string>

#include "compare/png_reader.h"
#include "importers/openscad/stl_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

std::string csgray(const std::string& args) { return test::csgray_binary() + " " + args; }

// A 20-unit cube at the origin; the `%` box sits at x = 30..40, far from it.
const char* const kWithBackground =
    "cube(size = [20, 20, 20], center = false);\n"
    "%multmatrix([[1, 0, 0, 30], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [10, 10, 10], center = false);\n"
    "#multmatrix([[1, 0, 0, 5], [0, 1, 0, 5], [0, 0, 1, 15], [0, 0, 0, 1]]) cube(size = [4, 4, 10], center = false);\n";
const char* const kWithout =
    "cube(size = [20, 20, 20], center = false);\n"
    "multmatrix([[1, 0, 0, 5], [0, 1, 0, 5], [0, 0, 1, 15], [0, 0, 0, 1]]) cube(size = [4, 4, 10], center = false);\n";

TEST(ModifiersCli, ConvertLeavesTheBackgroundObjectOut) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), kWithBackground);
    std::string out;
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("o.csg")), &out), 0) << out;
    std::string text = test::read_file(dir.file("o.csg"));
    EXPECT_EQ(text.find("30"), std::string::npos) << text;  // no trace of the `%` box's placement
    EXPECT_EQ(text.find('%'), std::string::npos) << text;
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("o.stl")), &out), 0) << out;
    TriangleMesh mesh;
    ASSERT_TRUE(openscad::read_stl_file(dir.file("o.stl"), mesh).ok);
    ASSERT_FALSE(mesh.vertices.empty());
    double max_x = -1e300, max_z = -1e300;
    for (const Vec3& v : mesh.vertices) max_x = std::max(max_x, v.x), max_z = std::max(max_z, v.z);
    EXPECT_NEAR(max_x, 20, 1e-6);  // the cube alone: the `%` box (to x = 40) is not in the mesh
    EXPECT_NEAR(max_z, 25, 1e-6);  // the `#` box is (to z = 25)
}

// A `%` part that cannot be built (here an import of a missing file) is no part of the model:
// render still draws the model and says what it left out; convert never reads the `%` part.
TEST(ModifiersCli, ABackgroundPartThatCannotBeBuiltDoesNotStopTheModel) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), "cube(size = [20, 20, 20], center = false);\n"
                                        "%import(file = \"" + dir.file("missing.stl") + "\", layer = \"\", origin = [0, 0], scale = 1, "
                                        "convexity = 1, $fn = 0, $fa = 12, $fs = 2, timestamp = 0);\n");
    std::string out;
    EXPECT_EQ(test::run_command(csgray("render " + dir.file("m.csg") + " --size 40x30 -o " + dir.file("m.png")), &out), 0) << out;
    EXPECT_NE(out.find("not drawn as OpenSCAD's preview draws them"), std::string::npos) << out;
    EXPECT_NE(out.find("missing.stl"), std::string::npos) << out;
    EXPECT_EQ(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("o.csg")), &out), 0) << out;
    // A `#` part is part of the model: the same failure there is the model's.
    test::write_file(dir.file("h.csg"), "cube(size = [20, 20, 20], center = false);\n"
                                        "#import(file = \"" + dir.file("missing.stl") + "\", layer = \"\", origin = [0, 0], scale = 1, "
                                        "convexity = 1, $fn = 0, $fa = 12, $fs = 2, timestamp = 0);\n");
    EXPECT_NE(test::run_command(csgray("render " + dir.file("h.csg") + " --size 40x30 -o " + dir.file("h.png")), &out), 0) << out;
}

TEST(ModifiersCli, CompareAndTheExactMeshSeeOnlyTheModel) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), kWithBackground);
    test::write_file(dir.file("plain.csg"), kWithout);
    std::string out;
    // The same picture for compare as the model without modifiers...
    EXPECT_EQ(test::run_command(csgray("compare " + dir.file("m.csg") + " --against " + dir.file("plain.csg") +
                                       " --size 80x60 --report " + dir.file("a")),
                                &out),
              0)
        << out;
    EXPECT_NE(out.find("agree: 1/1"), std::string::npos) << out;
    // ...and the cpu tracer agrees with CGAL's exact mesh of the model (the mesh column).
    EXPECT_EQ(test::run_command(csgray("compare " + dir.file("m.csg") + " --renderers cpu,mesh --size 80x60 --report " +
                                       dir.file("b")),
                                &out),
              0)
        << out;
}

TEST(ModifiersCli, RenderDrawsTheBackgroundObjectTranslucent) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), kWithBackground);
    test::write_file(dir.file("plain.csg"), kWithout);
    std::string out;
    const std::string view = " --camera=35,5,5,0,0,0,120 --imgsize=120,90 -o ";  // from above, the `%` box centred
    ASSERT_EQ(test::run_command(csgray("render " + dir.file("m.csg") + view + dir.file("m.png")), &out), 0) << out;
    ASSERT_EQ(test::run_command(csgray("render " + dir.file("plain.csg") + view + dir.file("p.png")), &out), 0) << out;
    compare::RgbImage m, p;
    ASSERT_TRUE(compare::read_png_rgb(dir.file("m.png"), m).ok);
    ASSERT_TRUE(compare::read_png_rgb(dir.file("p.png"), p).ok);
    const Rgb8 a = m.pixels[size_t(45) * 120 + 60], b = p.pixels[size_t(45) * 120 + 60];
    EXPECT_EQ(b.r, 255);  // the background there without it
    EXPECT_EQ(b.b, 229);
    // With it, a grey between the background and OpenSCAD's 180 grey: half of each, or so.
    EXPECT_LT(a.r, 240);
    EXPECT_GT(a.r, 150);
    EXPECT_LT(std::abs(int(a.r) - int(a.g)), 3);
    // From a .scad, through openscad's .csg export (which keeps the modifiers), the same picture.
    if (!test::have_openscad()) GTEST_SKIP() << "openscad is not installed (apt-get install openscad)";
    test::write_file(dir.file("s.scad"), kWithBackground);
    ASSERT_EQ(test::run_command(csgray("render " + dir.file("s.scad") + view + dir.file("s.png")), &out), 0) << out;
    compare::RgbImage s;
    ASSERT_TRUE(compare::read_png_rgb(dir.file("s.png"), s).ok);
    const Rgb8 c = s.pixels[size_t(45) * 120 + 60];
    EXPECT_TRUE(c.r == a.r && c.g == a.g && c.b == a.b) << int(c.r) << " " << int(c.g) << " " << int(c.b);
}

}  // namespace
}  // namespace csgray
