// The look flags and the image output as a user types them: --colorscheme, --render/--preview,
// -o - and -o with an extension render cannot write.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/exit_codes.h"
#include "compare/png_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

constexpr const char* kModel = "difference() { cube(size = [10, 10, 10], center = true); sphere(r = 6); }\n";

std::string model_file(const test::TempDir& dir) {
    std::string path = dir.file("m.csg");
    test::write_file(path, kModel);
    return path;
}

std::string render(const std::string& args) { return test::csgray_binary() + " render " + args; }

TEST(LookCli, UnknownColorSchemeIsAUsageErrorListingTheKnownOnes) {
    test::TempDir dir;
    std::string out;
    int rc = test::run_command(render(model_file(dir) + " --size 20x10 --colorscheme Cornfeld -o " + dir.file("a.png")), &out);
    EXPECT_EQ(rc, cli::kExitUsage) << out;
    EXPECT_NE(out.find("unknown colour scheme 'Cornfeld'"), std::string::npos) << out;
    EXPECT_NE(out.find("'Cornfield'"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("a.png")));
}

TEST(LookCli, RenderCompareAndViewTakeTheLookFlags) {
    std::string out;
    for (const char* command : {"render", "compare", "view"}) {
        ASSERT_EQ(test::run_command(test::csgray_binary() + " " + command + " --help", &out), 0) << out;
        for (const char* flag : {"--colorscheme", "--render", "--preview"})
            EXPECT_NE(out.find(flag), std::string::npos) << command << " --help lacks " << flag;
    }
    test::TempDir dir;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " compare " + model_file(dir) + " --colorscheme Nope --report " +
                                    dir.file("r"), &out),
              cli::kExitUsage) << out;
    EXPECT_NE(out.find("unknown colour scheme 'Nope'"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("r")));
}

TEST(LookCli, RenderAndPreviewExcludeEachOther) {
    test::TempDir dir;
    std::string out;
    EXPECT_NE(test::run_command(render(model_file(dir) + " --render --preview -o " + dir.file("a.png")), &out), 0);
    EXPECT_NE(out.find("--render or --preview"), std::string::npos) << out;
}

// --render drops color(), as openscad --render does: the blue block and the red cutter's faces
// (tests/cli/preview_look_test.cpp compares both looks with openscad per pixel).
TEST(LookCli, RenderDropsObjectColours) {
    test::TempDir dir;
    std::string model = dir.file("c.csg"), out;
    test::write_file(model, "union() { color([0, 0, 1, 1]) cube(size = [4, 4, 4]); }\n");
    for (const char* mode : {"--preview", "--render"}) {
        std::string png = dir.file(std::string(mode + 2) + ".png");
        ASSERT_EQ(test::run_command(render(model + " " + mode + " --size 80x60 -o " + png), &out), 0) << out;
        compare::RgbImage img;
        ASSERT_TRUE(compare::read_png_rgb(png, img).ok);
        EXPECT_EQ(img.pixels[0].r, 255);  // Cornfield's background either way
        EXPECT_EQ(img.pixels[0].g, 255);
        EXPECT_EQ(img.pixels[0].b, 229);
        size_t blue = 0;
        for (const Rgb8& p : img.pixels) blue += p.b > p.r + 20;
        if (std::string(mode) == "--preview") EXPECT_GT(blue, 100u) << mode;
        else EXPECT_EQ(blue, 0u) << mode;
    }
}

TEST(LookCli, DashOutputIsAPngOnStandardOutput) {
    test::TempDir dir;
    std::string out;
    std::string png = dir.file("stdout.png");
    ASSERT_EQ(test::run_command("(" + render(model_file(dir) + " --size 32x24 -o - > " + png) + ")", &out), 0) << out;
    compare::RgbImage img;
    Status st = compare::read_png_rgb(png, img);
    ASSERT_TRUE(st.ok) << st.message;
    EXPECT_EQ(img.width, 32);
    EXPECT_EQ(img.height, 24);
}

TEST(LookCli, OutputExtensionRenderCannotWriteIsAnError) {
    test::TempDir dir;
    std::string model = model_file(dir), out;
    EXPECT_NE(test::run_command(render(model + " --size 20x10 -o " + dir.file("a.stl")), &out), 0);
    EXPECT_NE(out.find("csgray convert"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("a.stl")));
    EXPECT_NE(test::run_command(render(model + " --size 20x10 -o " + dir.file("a.jpg")), &out), 0);
    EXPECT_NE(out.find("PNG"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("a.jpg")));
    EXPECT_EQ(test::run_command(render(model + " --size 20x10 -o " + dir.file("a.PNG")), &out), 0) << out;
}

TEST(LookCli, FreecadSchemeIsGreyOnFreecadsGradient) {
    // FreeCAD's own defaults (its Classic Colors preference pack): BackgroundColor2 51,51,101 at
    // the top, BackgroundColor3 151,151,170 at the bottom, DefaultShapeColor 204,204,204.
    test::TempDir dir;
    std::string out;
    const std::string doc = test::source_path("tests/importers/freecad/fixtures/booleans.FCStd");
    std::string png = dir.file("fc.png");
    ASSERT_EQ(test::run_command(render("'" + doc + "' --size 40x30 -o " + png), &out), 0) << out;
    compare::RgbImage img;
    ASSERT_TRUE(compare::read_png_rgb(png, img).ok);
    EXPECT_EQ(img.pixels[0].r, 51);
    EXPECT_EQ(img.pixels[0].b, 101);
    const Rgb8 bottom = img.pixels[size_t(img.height - 1) * img.width];
    EXPECT_EQ(bottom.r, 151);
    EXPECT_EQ(bottom.b, 170);
    size_t grey = 0;
    for (const Rgb8& p : img.pixels) grey += p.r == p.g && p.g == p.b && p.r > 0;
    EXPECT_GT(grey, 20u) << "no grey surface";
}

}  // namespace
}  // namespace csgray
