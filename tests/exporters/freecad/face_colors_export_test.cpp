// Colours through `convert`, both ways, judged by the real FreeCAD: a coloured .csg becomes an
// .FCStd that freecadcmd opens and recomputes, whose GuiDocument.xml (parsed as FreeCAD stores
// it, tests/exporters/freecad/freecad_colors_check.py) gives each object FreeCAD shows the
// colour of the .csg; csgray reads the colours back. A coloured .FCStd made by freecadcmd
// (tests/importers/freecad/face_colors.py) becomes a .csg with color() per object.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "importers/freecad/fcstd_reader.h"
#include "pipeline/model.h"
#include "test_helpers.h"

namespace csgray {
namespace {

bool have_freecadcmd() { return test::run_command("command -v freecadcmd >/dev/null 2>&1") == 0; }

std::string freecadcmd(const test::TempDir& dir, const std::string& script, const std::string& env) {
    std::string log;
    test::run_command("cd " + dir.path() + " && HOME=" + dir.path() + " " + env + " timeout 120 freecadcmd " +
                          test::source_path(script) + " 2>&1",
                      &log);
    return log;
}

// .csg colours as the writer stores them in FreeCAD's 0xRRGGBBTT: bytes.
int byte(double v) { return int(std::lround(v * 255)); }

TEST(FreecadColourExport, ColouredCsgOpensInFreecadWithItsColours) {
    if (!have_freecadcmd()) GTEST_SKIP() << "freecadcmd not installed (Debian: freecad-python3)";
    test::TempDir dir;
    // A cut (FreeCAD shows only the Cut, in its base's colour) and a lone translucent cube.
    test::write_file(dir.file("cut.csg"),
                     "difference() {\n  color([1, 0, 0, 1]) cube(size = [10, 10, 10]);\n"
                     "  color([0, 0, 1, 0.5]) sphere(r = 6);\n}\n");
    test::write_file(dir.file("glass.csg"), "color([0.2, 0.6, 0.4, 0.25]) cube(size = [5, 5, 5]);\n");
    for (const char* name : {"cut", "glass"}) {
        std::string out;
        ASSERT_EQ(test::run_command(test::csgray_binary() + " convert " + dir.file(std::string(name) + ".csg") + " " +
                                        dir.file(std::string(name) + ".FCStd") + " 2>&1",
                                    &out),
                  0)
            << out;
    }
    const std::string cut = dir.file("cut.FCStd"), glass = dir.file("glass.FCStd");
    std::string log = freecadcmd(dir, "tests/exporters/freecad/freecad_colors_check.py",
                                 "CSGRAY_FCSTD=" + cut + ":" + glass + " CSGRAY_RESULT=" + dir.file("result.json"));
    std::ifstream in(dir.file("result.json"));
    ASSERT_TRUE(in) << "freecad_colors_check.py wrote nothing:\n" << log;
    nlohmann::json result = nlohmann::json::parse(in);
    struct Want {
        std::string file;
        int r, g, b, transparency;
    };
    for (const Want& w : {Want{cut, 255, 0, 0, 0}, Want{glass, byte(0.2), byte(0.6), byte(0.4), 75}}) {
        const nlohmann::json& r = result[w.file];
        ASSERT_FALSE(r.contains("exception")) << w.file << ": " << r["exception"];
        EXPECT_TRUE(r["errors"].empty()) << w.file << ": " << r["errors"];
        ASSERT_EQ(r["shown"].size(), 1u) << w.file << ": " << r["shown"];
        const nlohmann::json& look = r["looks"][r["shown"][0].get<std::string>()];
        EXPECT_EQ(look["shape_color"], nlohmann::json::array({w.r, w.g, w.b})) << w.file << ": " << look;
        EXPECT_EQ(look["transparency"], w.transparency) << w.file;
        // DiffuseColor: one entry, the same colour, its transparency byte (0 = opaque) to match.
        ASSERT_EQ(look["diffuse"].size(), 1u) << w.file << ": " << look;
        EXPECT_EQ(look["diffuse"][0], nlohmann::json::array({w.r, w.g, w.b, byte(w.transparency / 100.0)})) << w.file;
    }
    // csgray reads back what FreeCAD would show: the cut's leaves in its colour, the cube's alpha.
    Tree tree;
    ASSERT_TRUE(freecad::read_fcstd_file(cut, tree).ok);
    ASSERT_EQ(tree.primitives.size(), 2u);
    for (const Primitive& p : tree.primitives) {
        EXPECT_TRUE(p.has_color);
        EXPECT_FLOAT_EQ(p.color.r, 1.f);
        EXPECT_FLOAT_EQ(p.color.g, 0.f);
        EXPECT_FLOAT_EQ(p.color.a, 1.f);
    }
    ASSERT_TRUE(freecad::read_fcstd_file(glass, tree).ok);
    ASSERT_EQ(tree.primitives.size(), 1u);
    EXPECT_NEAR(tree.primitives[0].color.g, 0.6, 0.5 / 255);
    EXPECT_NEAR(tree.primitives[0].color.a, 0.25, 1e-6);
}

TEST(FreecadColourExport, ColouredFcstdBecomesCsgWithColor) {
    if (!have_freecadcmd()) GTEST_SKIP() << "freecadcmd not installed (Debian: freecad-python3)";
    test::TempDir dir;
    std::string log = freecadcmd(dir, "tests/importers/freecad/face_colors.py", "CSGRAY_OUT=" + dir.path());
    std::ifstream in(dir.file("face_colors.json"));
    ASSERT_TRUE(in) << "face_colors.py wrote nothing:\n" << log;
    nlohmann::json ref = nlohmann::json::parse(in);
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " convert " + dir.file("face_colors.FCStd") + " " +
                                    dir.file("out.csg") + " 2>&1",
                                &out),
              0)
        << out;
    // The face-coloured box keeps one colour, and says so, naming it.
    EXPECT_NE(out.find("Box"), std::string::npos) << out;
    EXPECT_NE(out.find("per-face colours"), std::string::npos) << out;
    EXPECT_NE(test::read_file(dir.file("out.csg")).find("color(["), std::string::npos);
    Tree tree;
    Diagnostics diagnostics;
    ASSERT_TRUE(pipeline::load_tree(dir.file("out.csg"), {}, tree, diagnostics).ok);
    ASSERT_EQ(tree.primitives.size(), 3u);
    for (const Primitive& p : tree.primitives) {
        ASSERT_TRUE(p.has_color);
        if (p.kind == PrimitiveKind::Sphere) {  // Glass: ShapeColor, alpha from Transparency
            EXPECT_NEAR(p.color.b, ref["glass"]["color"][2].get<double>() / 255, 1e-6);
            EXPECT_NEAR(p.color.a, 1 - ref["glass"]["transparency"].get<double>() / 100, 1e-6);
        } else if (p.kind == PrimitiveKind::Cone) {  // Plain: FreeCAD's default grey
            EXPECT_NEAR(p.color.r, ref["plain_default"][0].get<double>() / 255, 1e-6);
            EXPECT_FLOAT_EQ(p.color.a, 1.f);
        } else {  // Box: each face its own colour, one face each: the first face's wins the tie
            EXPECT_NEAR(p.color.r, ref["faces"][0]["color"][0].get<double>() / 255, 1e-6);
            EXPECT_NEAR(p.color.g, ref["faces"][0]["color"][1].get<double>() / 255, 1e-6);
            EXPECT_NEAR(p.color.b, ref["faces"][0]["color"][2].get<double>() / 255, 1e-6);
        }
    }
}

}  // namespace
}  // namespace csgray
