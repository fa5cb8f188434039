// Translucent layers against the real thing: the PNG `openscad --preview` (2021.01, under
// xvfb-run) draws for models with `#`, `%` and color(c, 0.5), and the compositing of
// core/translucent_layers.h over csgray's hits from the same camera, on cpu and through the gpu
// batch path (llvmpipe in CI). Same colour per pixel within kTolerance away from the outlines
// and edges of the model and of every overlay (compare/edge_mask.h).
//
// The frames are csgray's own, as `csgray render` makes them (the Cornfield look, csgray's copy
// of OpenSCAD's preview light, the layers), so the test judges what users see; the light alone
// is judged against OpenSCAD by the colour-scheme goldens (preview_look_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli/camera_options.h"
#include "compare/edge_mask.h"
#include "compare/png_reader.h"
#include "core/frame_io.h"
#include "core/render_frame.h"
#include "core/translucent_layers.h"
#include "gpu_renderer/gpu_test_support.h"
#include "pipeline/backends.h"
#include "pipeline/model.h"
#include "pipeline/overlay_passes.h"
#include "openscad_scheme_names.h"
#include "test_helpers.h"

namespace csgray {
namespace {

constexpr int kWidth = 200, kHeight = 150;
const char* const kCameraFlag = "--camera=0,0,0,55,0,25,140";
// Per channel, 0..255. OpenGL interpolates normals and rounds in 8 bits per blend; the rest
// is what the two renderers must agree on. A missing layer is off by 40 or more on the test
// models (a 50% grey over the yellow, a 50% red over the background).
constexpr int kTolerance = 8;

struct Traced {
    Frame frame;
    Frame single;  // the same hits before compositing: what csgray drew before layers
    std::vector<uint8_t> edges;  // model's and overlays' outlines and creases, dilated by a pixel
};

void add_edges(std::vector<uint8_t>& into, const Frame& f, const Camera& cam) {
    std::vector<uint8_t> e = compare::edge_pixels(f, cam);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            if (!e[size_t(y) * f.width + x]) continue;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int nx = x + dx, ny = y + dy;
                    if (nx >= 0 && ny >= 0 && nx < f.width && ny < f.height) into[size_t(ny) * f.width + nx] = 1;
                }
        }
}

// The frame csgray's renderer makes (FrameRenderer: the look, the light, the layers), as
// `csgray render` draws it.
void trace_like_openscad(const std::string& path, const std::string& backend_name, const Look& look, Traced& out) {
    pipeline::LoadOptions lo;
    lo.fidelity = openscad::Fidelity::Faceted;  // openscad's own polygons
    lo.overlays = true;                         // as render asks for them
    pipeline::Model model;
    Status st = pipeline::load(path, lo, model);
    ASSERT_TRUE(st.ok) << st.to_string();
    const pipeline::Backend* backend = pipeline::find_backend(backend_name);
    ASSERT_NE(backend, nullptr);
    std::unique_ptr<Renderer> renderer;
    st = backend->create(model, {}, renderer);
    ASSERT_TRUE(st.ok) << st.to_string();
    pipeline::OverlayRenderers overlays;
    st = pipeline::create_overlay_renderers(*backend, model, {}, overlays);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(overlays.passes.size(), model.overlays.size());

    cli::OpenScadCameraArgs args;
    args.camera = std::string(kCameraFlag).substr(9);
    Camera cam;
    ASSERT_TRUE(cli::openscad_camera(args, model.scene.bounds, kWidth, kHeight, cam).ok);
    // The frame as `csgray render` makes it: csgray's look (Cornfield) and light, the layers.
    TraceStats stats;
    FrameRenderer fr;
    st = fr.render(*renderer, model.scene, cam, kWidth, kHeight, stats, look, overlays.passes);
    ASSERT_TRUE(st.ok) << st.to_string();
    out.frame = fr.frame();
    // The single hits without layers, shaded the same way: what csgray drew before layers.
    const Vec3 light = preview_light(cam);
    std::vector<Ray> rays(size_t(kWidth) * kHeight);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) rays[size_t(y) * kWidth + x] = cam.primary_ray(x, y, kWidth, kHeight);
    std::vector<RayHit> hits(rays.size());
    st = renderer->trace(rays, hits, stats);
    Frame& f = out.single;
    f.resize(kWidth, kHeight);
    for (size_t i = 0; i < rays.size(); ++i)
        f.color[i] = hits[i].hit() ? preview_shade(surface_base_color(look, model.scene.primitives[hits[i].primitive]),
                                                   hits[i].normal, light)
                                   : look.background;
    ASSERT_TRUE(st.ok) << st.to_string();

    out.edges.assign(rays.size(), 0);
    add_edges(out.edges, out.frame, cam);
    for (const OverlayPass& o : overlays.passes) {
        Frame alone;
        ASSERT_TRUE(render_frame(*o.renderer, *o.scene, cam, kWidth, kHeight, stats, alone).ok);
        add_edges(out.edges, alone, cam);
    }
}

struct Agreement {
    size_t compared = 0, differing = 0, layered = 0;
    int worst = 0;
    std::string first;
};

Agreement agreement(const compare::RgbImage& theirs, const Traced& ours, bool single = false) {
    Agreement a;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            size_t i = size_t(y) * kWidth + x;
            if (ours.edges[i]) continue;
            const auto& t = theirs.pixels[i];
            const Rgb8& o = (single ? ours.single : ours.frame).color[i];
            int d = std::max({std::abs(int(t.r) - o.r), std::abs(int(t.g) - o.g), std::abs(int(t.b) - o.b)});
            ++a.compared;
            a.worst = std::max(a.worst, d);
            if (d > kTolerance) {
                if (a.differing++ == 0)
                    a.first = "(" + std::to_string(x) + "," + std::to_string(y) + ") openscad " + std::to_string(t.r) + " " +
                              std::to_string(t.g) + " " + std::to_string(t.b) + ", csgray " + std::to_string(o.r) + " " +
                              std::to_string(o.g) + " " + std::to_string(o.b);
            }
        }
    return a;
}

// Writes the model, has openscad draw its preview, and compares csgray's frame with it.
void expect_like_preview(const std::string& csg, const std::string& backend, const std::string& scheme = "Cornfield") {
    if (test::run_command("command -v openscad && command -v xvfb-run") != 0)
        GTEST_SKIP() << "needs openscad and xvfb-run (apt-get install openscad xvfb)";
    test::TempDir dir;
    std::ofstream(dir.file("m.csg")) << csg;
    std::string png = dir.file("openscad.png"), log;
    ColorScheme colors;
    ASSERT_TRUE(find_color_scheme(scheme, colors).ok) << scheme;
    ASSERT_EQ(test::run_command("cd " + dir.path() + " && xvfb-run -a openscad --preview --colorscheme='" + scheme + "' " + kCameraFlag +
                                    " --imgsize=" + std::to_string(kWidth) + "," + std::to_string(kHeight) + " -o " + png +
                                    " m.csg",
                                &log),
              0)
        << log;
    compare::RgbImage theirs;
    ASSERT_TRUE(compare::read_png_rgb(png, theirs).ok);
    ASSERT_EQ(theirs.width, kWidth);
    ASSERT_EQ(theirs.height, kHeight);
    Traced ours;
    trace_like_openscad(dir.file("m.csg"), backend, make_look(colors, LookMode::Preview), ours);
    if (::testing::Test::HasFatalFailure()) return;
    Agreement a = agreement(theirs, ours);
    // For a look at a failure: CSGRAY_GOLDEN_DUMP=DIR keeps both pictures there.
    if (const char* keep = std::getenv("CSGRAY_GOLDEN_DUMP")) {
        std::string mine;
        if (encode_png(ours.frame, mine).ok) {
            const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
            test::write_file(std::string(keep) + "/" + name + ".csgray.png", mine);
            test::write_file(std::string(keep) + "/" + name + ".openscad.png", test::read_file(png));
        }
    }
    EXPECT_GT(a.compared, size_t(kWidth) * kHeight / 2);
    // The check has teeth: the single-hit frame (no layers, no overlays) fails it widely.
    EXPECT_GT(agreement(theirs, ours, true).differing, 80u);
    EXPECT_EQ(a.differing, 0u) << scheme << ": " << a.differing << " of " << a.compared << " pixels differ by more than " << kTolerance
                               << " (worst " << a.worst << "); first " << a.first;
}

// A 50% grey `%` box in front of and beside the yellow model: over the background, over the
// model, and its back faces seen through its front ones.
const char* const kBackground =
    "cube(size = [20, 20, 10], center = true);\n"
    "%multmatrix([[1, 0, 0, 8], [0, 1, 0, -16], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [12, 8, 8], center = true);\n";
// A `#` cutter through the back of the model, below its top: the notch it cuts is hidden from
// this camera, the whole cutter is drawn in 50% red, sticking out on both sides over the
// background and in front of the model's right face. (The faces a `#` cutter cuts into the
// model OpenSCAD paints in the scheme's cut colour under the red: docs/translucency.md.)
const char* const kHighlight =
    "difference() {\n"
    "  cube(size = [20, 20, 10], center = true);\n"
    "  #multmatrix([[1, 0, 0, 0], [0, 1, 0, 7], [0, 0, 1, -4], [0, 0, 0, 1]]) cube(size = [34, 6, 4], center = true);\n"
    "}\n";
// A `#` cutter through the top edge: the notch's cut faces (the scheme's cut colour) seen
// through the translucent red of the cutter, as OpenSCAD's preview draws them.
const char* const kHighlightNotch =
    "difference() {\n"
    "  cube(size = [20, 20, 10], center = true);\n"
    "  #multmatrix([[1, 0, 0, 14], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [16, 6, 30], center = true);\n"
    "}\n";
// A half-transparent blue part of the model, beside an opaque one.
const char* const kAlpha =
    "cube(size = [20, 20, 10], center = true);\n"
    "multmatrix([[1, 0, 0, 0], [0, 1, 0, -22], [0, 0, 1, 0], [0, 0, 0, 1]]) color([0, 0, 1, 0.5]) cube(size = [10, 10, 10], center = true);\n";

// Every installed scheme (and the built-in Cornfield): OpenSCAD's fixed highlight and
// background colours over each scheme's base, cut and background colours, on the cpu.
class TranslucencyGoldenScheme : public ::testing::TestWithParam<std::string> {};
TEST_P(TranslucencyGoldenScheme, ModifiersAndAlphaMatchOpenScadPreview) {
    for (const char* model : {kBackground, kHighlightNotch, kAlpha}) {
        expect_like_preview(model, "cpu", GetParam());
        if (::testing::Test::HasFailure()) return;
    }
}
INSTANTIATE_TEST_SUITE_P(Schemes, TranslucencyGoldenScheme, ::testing::ValuesIn(test::openscad_scheme_names()),
                         [](const auto& info) { return test::parameter_name(info.param); });

TEST(TranslucencyGolden, BackgroundModifierMatchesOpenScadPreviewOnCpu) { expect_like_preview(kBackground, "cpu"); }
TEST(TranslucencyGolden, HighlightModifierMatchesOpenScadPreviewOnCpu) { expect_like_preview(kHighlight, "cpu"); }
TEST(TranslucencyGolden, HighlightedCutterShowsTheCutFacesThroughItOnCpu) { expect_like_preview(kHighlightNotch, "cpu"); }
TEST(TranslucencyGolden, AlphaColorMatchesOpenScadPreviewOnCpu) { expect_like_preview(kAlpha, "cpu"); }
TEST(TranslucencyGolden, BackgroundModifierMatchesOpenScadPreviewOnGpu) {
    CSGRAY_SKIP_WITHOUT_GPU();
    expect_like_preview(kBackground, "gpu");
}
TEST(TranslucencyGolden, HighlightModifierMatchesOpenScadPreviewOnGpu) {
    CSGRAY_SKIP_WITHOUT_GPU();
    expect_like_preview(kHighlight, "gpu");
}
TEST(TranslucencyGolden, AlphaColorMatchesOpenScadPreviewOnGpu) {
    CSGRAY_SKIP_WITHOUT_GPU();
    expect_like_preview(kAlpha, "gpu");
}

}  // namespace
}  // namespace csgray
