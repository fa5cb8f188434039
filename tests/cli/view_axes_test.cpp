// `render --view=axes,scales` against openscad 2021.01's own PNG with the same flags (under
// xvfb-run): the axis lines, ticks and the corner cross lie where openscad draws them. Lines are
// 1 pixel wide and GL's and csgray's rasterization may place one a pixel apart, so each dark
// (or red/green/blue) pixel of one image must have one of the same class within 2 pixels in the
// other.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "silhouette_support.h"

namespace csgray {
namespace {

bool dark(const Rgb8& p) { return p.r < 60 && p.g < 60 && p.b < 60; }
bool red(const Rgb8& p) { return p.r > 200 && p.g < 60 && p.b < 60; }
bool blue(const Rgb8& p) { return p.b > 200 && p.r < 60 && p.g < 60; }

struct Match {
    size_t count = 0, matched = 0;
};

// How many `cls` pixels of a have one within `radius` in b.
Match near_match(const compare::RgbImage& a, const compare::RgbImage& b, const std::function<bool(const Rgb8&)>& cls,
                 int radius = 2) {
    Match m;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!cls(a.pixels[size_t(y) * a.width + x])) continue;
            ++m.count;
            bool found = false;
            for (int dy = -radius; dy <= radius && !found; ++dy)
                for (int dx = -radius; dx <= radius && !found; ++dx) {
                    int nx = x + dx, ny = y + dy;
                    found = nx >= 0 && ny >= 0 && nx < b.width && ny < b.height && cls(b.pixels[size_t(ny) * b.width + nx]);
                }
            m.matched += found;
        }
    return m;
}

void expect_lines_agree(const compare::RgbImage& o, const compare::RgbImage& c, const std::function<bool(const Rgb8&)>& cls,
                        size_t at_least, const std::string& what) {
    Match oc = near_match(o, c, cls), co = near_match(c, o, cls);
    std::printf("%s: openscad %zu pixels (%zu matched), csgray %zu (%zu matched)\n", what.c_str(), oc.count, oc.matched,
                co.count, co.matched);
    EXPECT_GE(oc.count, at_least) << what;
    EXPECT_GE(oc.matched, oc.count * 95 / 100) << what;
    EXPECT_GE(co.matched, co.count * 95 / 100) << what;
}

constexpr const char* kCube =
    "multmatrix([[1, 0, 0, 6], [0, 1, 0, 4], [0, 0, 1, 3], [0, 0, 0, 1]]) {\n"
    "  cube(size = [8, 6, 5], center = false);\n"
    "}\n";

TEST(ViewAxes, AxesAndCornerCrossLieWhereOpenScadDrawsThem) {
    if (!test::have_openscad_png()) GTEST_SKIP() << "needs openscad and xvfb-run (apt-get install openscad xvfb)";
    test::TempDir dir;
    std::ofstream(dir.file("m.csg")) << kCube;
    const std::string flags = "--view=axes --camera=2,1,0,60,0,35,60 --imgsize=200,150";
    test::openscad_png(dir.file("m.csg"), flags, dir.file("openscad.png"));
    test::csgray_render(dir.file("m.csg") + " --fidelity faceted " + flags, dir.file("csgray.png"));
    compare::RgbImage o = test::read_png(dir.file("openscad.png")), c = test::read_png(dir.file("csgray.png"));
    ASSERT_EQ(o.width, c.width);
    expect_lines_agree(o, c, dark, 150, "axes (dark)");
    expect_lines_agree(o, c, red, 4, "corner x (red)");
    expect_lines_agree(o, c, blue, 4, "corner z (blue)");
    // Teeth: without --view=axes nothing is dark, so the match above is the overlay's.
    test::csgray_render(dir.file("m.csg") + " --camera=2,1,0,60,0,35,60 --imgsize=200,150",
                        dir.file("plain.png"));
    EXPECT_EQ(near_match(test::read_png(dir.file("plain.png")), o, dark).count, 0u);
}

TEST(ViewAxes, ScaleTicksAndOrthoLieWhereOpenScadDrawsThem) {
    if (!test::have_openscad_png()) GTEST_SKIP() << "needs openscad and xvfb-run (apt-get install openscad xvfb)";
    test::TempDir dir;
    std::ofstream(dir.file("m.csg")) << kCube;
    const std::string flags = "--view=axes,scales --projection=o --camera=0,0,0,70,0,20,40 --imgsize=200,150";
    test::openscad_png(dir.file("m.csg"), flags, dir.file("openscad.png"));
    test::csgray_render(dir.file("m.csg") + " --fidelity faceted " + flags, dir.file("csgray.png"));
    compare::RgbImage o = test::read_png(dir.file("openscad.png")), c = test::read_png(dir.file("csgray.png"));
    ASSERT_EQ(o.width, c.width);
    expect_lines_agree(o, c, dark, 200, "axes and ticks (dark)");
}

TEST(ViewAxes, OtherOpenScadWordsWarnAndUnknownOnesAreRefused) {
    test::TempDir dir;
    std::ofstream(dir.file("m.csg")) << kCube;
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + dir.file("m.csg") +
                                    " --size 40x30 --view=axes,edges,crosshairs -o " + dir.file("a.png"),
                                &out),
              0)
        << out;
    EXPECT_NE(out.find("--view=edges is not supported"), std::string::npos) << out;
    EXPECT_NE(out.find("--view=crosshairs is not supported"), std::string::npos) << out;
    EXPECT_NE(test::run_command(test::csgray_binary() + " render " + dir.file("m.csg") + " --size 40x30 --view=axis -o " +
                                    dir.file("b.png"),
                                &out),
              0);
    EXPECT_NE(out.find("unknown word 'axis'"), std::string::npos) << out;
    EXPECT_EQ(test::run_command("test -e " + dir.file("b.png")), 1);
}

}  // namespace
}  // namespace csgray
