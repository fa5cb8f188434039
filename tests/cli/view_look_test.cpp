// `csgray view` paints with the same look as render: its GPU screenshot against the real
// `openscad --preview` PNG of the same model, camera and scheme.
#include <gtest/gtest.h>

#include <algorithm>

#include "compare/png_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// A cube with a coloured and an uncoloured cutter (the cut colour shows on the notch's walls).
constexpr const char* kModel = R"(difference() {
  cube(size = [10, 10, 10], center = true);
  color([1, 0, 0, 1]) cylinder($fn = 24, h = 20, r1 = 3, r2 = 3, center = true);
  multmatrix([[1, 0, 0, 1], [0, 1, 0, -7], [0, 0, 1, 1], [0, 0, 0, 1]]) cube(size = [6, 4, 6]);
}
)";

TEST(ViewLook, ScreenshotMatchesOpenScadPreviewOnTheModel) {
    CSGRAY_REQUIRE_OPENSCAD();
    if (test::run_command("command -v xvfb-run") != 0) GTEST_SKIP() << "xvfb-run not installed (apt-get install xvfb xauth)";
    test::TempDir dir;
    const std::string model = dir.file("m.csg");
    test::write_file(model, kModel);
    const std::string camera = " --camera=0,0,0,55,0,25,45 --imgsize=160,120 ";
    std::string out;
    ASSERT_EQ(test::run_command("xvfb-run -a openscad --preview --colorscheme=Metallic" + camera + "-o " +
                                    dir.file("openscad.png") + " " + model),
              0);
    // xvfb-run -a can race another test for a display: tried again.
    int rc = -1;
    for (int attempt = 0; attempt < 3 && rc != 0; ++attempt)
        rc = test::run_command("xvfb-run -a -s '-screen 0 640x480x24' " + test::csgray_binary() + " view " + model +
                                   " --fidelity faceted --colorscheme Metallic --keys i" + camera + "--frames 2 --screenshot " +
                                   dir.file("view.png") + " --force",
                               &out);
    ASSERT_EQ(rc, 0) << out;
    compare::RgbImage expected, shot;
    ASSERT_TRUE(compare::read_png_rgb(dir.file("openscad.png"), expected).ok);
    ASSERT_TRUE(compare::read_png_rgb(dir.file("view.png"), shot).ok) << out;
    ASSERT_EQ(shot.width, expected.width);
    ASSERT_EQ(shot.height, expected.height);
    // On the model (openscad's non-background pixels): the same colour, except under the
    // viewer's ground grid and axes (drawn over the lower part) and along edges.
    const Rgb8 bg = expected.pixels[0];
    size_t model_pixels = 0, same = 0;
    for (size_t i = 0; i < expected.pixels.size(); ++i) {
        Rgb8 a = expected.pixels[i], b = shot.pixels[i];
        if (a.r == bg.r && a.g == bg.g && a.b == bg.b) continue;
        ++model_pixels;
        same += std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}) <= 3;
    }
    EXPECT_GT(model_pixels, 3000u);
    EXPECT_GE(double(same), 0.85 * double(model_pixels)) << same << " of " << model_pixels << " model pixels match";
    // Metallic's background (#aaaaff) where nothing is drawn: the top-left corner (the overlay
    // that sits there is hidden by --keys i).
    EXPECT_EQ(shot.pixels[0].r, 0xaa);
    EXPECT_EQ(shot.pixels[0].b, 0xff);
}

}  // namespace
}  // namespace csgray
