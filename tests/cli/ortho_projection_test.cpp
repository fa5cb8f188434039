// `--projection=o` against the real thing: openscad 2021.01's own ortho PNG export (under
// xvfb-run) and csgray's render with the same flags show the same silhouette, on the cpu
// tracer and on the gpu batch path; the perspective render of the same flags does not.
#include <gtest/gtest.h>

#include <fstream>

#include "gpu_renderer/gpu_test_support.h"
#include "silhouette_support.h"

namespace csgray {
namespace {

// openscad's own .csg of the models: openscad and csgray read the same file, and csgray needs
// no openscad run to read it (each test stays one openscad run).
constexpr const char* kCutBlock =
    "difference() {\n"
    "  union() {\n"
    "    cube(size = [30, 20, 10], center = false);\n"
    "    multmatrix([[1, 0, 0, 30], [0, 1, 0, 10], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
    "      cylinder($fn = 24, $fa = 12, $fs = 2, h = 16, r1 = 10, r2 = 10, center = false);\n"
    "    }\n"
    "  }\n"
    "  multmatrix([[1, 0, 0, 12], [0, 1, 0, 10], [0, 0, 1, -1], [0, 0, 0, 1]]) {\n"
    "    cylinder($fn = 20, $fa = 12, $fs = 2, h = 12, r1 = 5, r2 = 5, center = false);\n"
    "  }\n"
    "}\n";
constexpr const char* kTiltedPair =
    "multmatrix([[0.866025, 0.17101, 0.469846, 0], [0, 0.939693, -0.34202, 0], [-0.5, 0.296198, 0.813798, 0], [0, 0, 0, 1]]) {\n"
    "  cube(size = [15, 15, 15], center = true);\n"
    "}\n"
    "multmatrix([[1, 0, 0, -4], [0, 1, 0, 6], [0, 0, 1, 14], [0, 0, 0, 1]]) {\n"
    "  sphere($fn = 24, $fa = 12, $fs = 2, r = 7);\n"
    "}\n";

#define SKIP_WITHOUT_OPENSCAD_PNG() \
    if (!test::have_openscad_png()) GTEST_SKIP() << "needs openscad and xvfb-run (apt-get install openscad xvfb)"

// openscad's PNG and csgray's for `flags`; returns the difference and leaves both images.
test::SilhouetteDiff compare_with_openscad(const test::TempDir& dir, const char* model, const std::string& flags,
                                           const std::string& renderer, const std::string& csgray_flags = "") {
    std::ofstream(dir.file("m.csg")) << model;
    test::openscad_png(dir.file("m.csg"), flags, dir.file("openscad.png"));
    // --fidelity faceted: the same polygons openscad draws.
    test::csgray_render(dir.file("m.csg") + " --fidelity faceted --renderer " + renderer + " " +
                            (csgray_flags.empty() ? flags : csgray_flags),
                        dir.file("csgray.png"));
    compare::RgbImage o = test::read_png(dir.file("openscad.png")), c = test::read_png(dir.file("csgray.png"));
    EXPECT_EQ(o.width, c.width);
    EXPECT_EQ(o.height, c.height);
    if (o.width != c.width || o.height != c.height) return {};
    return test::silhouette_diff(o, c);
}

void expect_same_silhouette(const test::SilhouetteDiff& d, size_t pixels, const std::string& what) {
    EXPECT_GT(d.area, pixels / 20) << what;
    EXPECT_EQ(d.away_from_outline, 0u) << what << ": " << d.differing << " pixels differ";
    EXPECT_LT(d.differing, d.area / 20) << what;
}

TEST(OrthoProjection, DefaultViewMatchesOpenScadsOrthoPng) {
    SKIP_WITHOUT_OPENSCAD_PNG();
    test::TempDir dir;
    // No --camera: viewall and autocenter from 55/0/25, as openscad frames it.
    expect_same_silhouette(compare_with_openscad(dir, kCutBlock, "--projection=o --imgsize=200,150", "cpu"), 200 * 150,
                           "default view");
}

TEST(OrthoProjection, GimbalCameraMatchesOpenScadsOrthoPngAndPerspectiveDoesNot) {
    SKIP_WITHOUT_OPENSCAD_PNG();
    test::TempDir dir;
    const std::string flags = "--camera=15,10,5,60,0,30,90 --imgsize=200,150";
    expect_same_silhouette(compare_with_openscad(dir, kCutBlock, "--projection=ortho " + flags, "cpu"), 200 * 150,
                           "gimbal");
    // The check has teeth: the perspective render of the same camera differs inside.
    test::csgray_render(dir.file("m.csg") + " --fidelity faceted " + flags, dir.file("persp.png"));
    test::SilhouetteDiff d = test::silhouette_diff(test::read_png(dir.file("openscad.png")), test::read_png(dir.file("persp.png")));
    EXPECT_GT(d.away_from_outline, 20u);
}

TEST(OrthoProjection, VectorCameraWithViewallMatchesOpenScadsOrthoPng) {
    SKIP_WITHOUT_OPENSCAD_PNG();
    test::TempDir dir;
    // Portrait, the distance from --viewall (the eye's direction from the vector camera).
    expect_same_silhouette(
        compare_with_openscad(dir, kTiltedPair, "--projection=o --camera=40,-70,30,0,0,0 --viewall --imgsize=150,200", "cpu"),
        150 * 200, "vector + viewall");
}

TEST(OrthoProjection, CameraCloseToTheModelSeesWhatIsBehindTheEyeAsOpenScad) {
    SKIP_WITHOUT_OPENSCAD_PNG();
    test::TempDir dir;
    // Distance 5 from a centre inside the pair: the eye is inside the model's bounds and ortho
    // (near plane 100 d behind the eye) still draws the parts behind it.
    expect_same_silhouette(compare_with_openscad(dir, kTiltedPair, "--projection=o --camera=0,0,5,55,0,25,5 --imgsize=200,150", "cpu"),
                           200 * 150, "close camera");
}

TEST(OrthoProjection, ModelWhollyBehindTheEyeIsDrawnAsOpenScadDrawsIt) {
    SKIP_WITHOUT_OPENSCAD_PNG();
    test::TempDir dir;
    // Looking straight down at z = -20 from z = -10: the sphere at the origin is 10 behind the
    // eye, inside glOrtho's near plane (100 d = 1000 behind), so openscad shows it.
    const char* sphere = "sphere($fn = 24, $fa = 12, $fs = 2, r = 1);\n";
    const std::string flags = "--camera=0,0,-20,0,0,0,10 --imgsize=200,150";
    expect_same_silhouette(compare_with_openscad(dir, sphere, "--projection=o " + flags, "cpu"), 200 * 150, "behind the eye");
    // Teeth: a camera clipped at the eye (perspective) shows nothing there.
    test::csgray_render(dir.file("m.csg") + " --fidelity faceted " + flags, dir.file("persp.png"));
    EXPECT_EQ(test::silhouette_diff(test::read_png(dir.file("persp.png")), test::read_png(dir.file("persp.png"))).area, 0u);
}

TEST(OrthoProjection, GpuBatchPathMatchesOpenScadsOrthoPng) {
    SKIP_WITHOUT_OPENSCAD_PNG();
    CSGRAY_SKIP_WITHOUT_GPU();
    test::TempDir dir;
    expect_same_silhouette(
        compare_with_openscad(dir, kTiltedPair, "--projection=o --camera=2,3,4,70,0,140,80 --imgsize=200,150", "gpu"), 200 * 150,
        "gpu gimbal");
}

TEST(OrthoProjection, EyeAndTargetTakeTheProjectionToo) {
    test::TempDir dir;
    std::ofstream(dir.file("m.csg")) << kTiltedPair;
    // The same line of sight in both projections; only the ortho one keeps the far sphere as
    // large as the near cube's scale says, so the two images differ.
    const std::string base = dir.file("m.csg") + " --fidelity faceted --size 120x90 --eye 60,-60,40 --target 0,0,0";
    test::csgray_render(base + " --projection=o", dir.file("o.png"));
    test::csgray_render(base, dir.file("p.png"));
    test::SilhouetteDiff d = test::silhouette_diff(test::read_png(dir.file("o.png")), test::read_png(dir.file("p.png")));
    EXPECT_GT(d.area, 100u);
    EXPECT_GT(d.differing, 0u);
    std::string out;
    EXPECT_NE(test::run_command(test::csgray_binary() + " render " + dir.file("m.csg") + " --projection=q -o " + dir.file("q.png"), &out), 0);
    EXPECT_NE(out.find("--projection expects 'o' or 'p'"), std::string::npos) << out;
}

}  // namespace
}  // namespace csgray
