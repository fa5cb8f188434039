// OpenSCAD's looks, pixel by pixel against the real `openscad --preview` and `openscad --render`
// PNGs of the same model and camera, for Cornfield and every scheme OpenSCAD installs:
// background, base colour, cut faces in the cut colour, color() on a kept and on a subtracted
// object (--render drops it), and the lighting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli/camera_options.h"
#include "compare/edge_mask.h"
#include "compare/png_reader.h"
#include "core/color_scheme.h"
#include "core/render_frame.h"
#include "pipeline/backends.h"
#include "pipeline/model.h"
#include "openscad_scheme_names.h"
#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;

// A cube with a cylinder (coloured: OpenSCAD's preview shows a coloured cutter's cut faces in its
// colour) and a block (uncoloured: the cut colour) taken out, and a coloured block kept beside it.
// Written as .csg so csgray reads it without openscad and openscad previews the very same text.
constexpr const char* kModel = R"(union() {
  difference() {
    cube(size = [10, 10, 10], center = true);
    color([1, 0, 0, 1]) cylinder($fn = 24, h = 20, r1 = 3, r2 = 3, center = true);
    multmatrix([[1, 0, 0, 1], [0, 1, 0, -7], [0, 0, 1, 1], [0, 0, 0, 1]]) cube(size = [6, 4, 6]);
  }
  color([0.2, 0.4, 1, 1]) multmatrix([[1, 0, 0, -5], [0, 1, 0, -9], [0, 0, 1, -5], [0, 0, 0, 1]]) cube(size = [4, 3, 4]);
}
)";
constexpr const char* kCamera = "0,0,0,55,0,25,45";
constexpr int kWidth = 200, kHeight = 150;
// Per channel, out of 255: GL may round the lit colour its own way (on llvmpipe the two agree to
// the unit); a wrong colour, cut flag or light direction is off by 20 or more.
constexpr int kTolerance = 2;

std::string shell_quote(const std::string& s) { return "'" + s + "'"; }

struct LookCase {
    std::string scheme;
    bool render = false;  // openscad --render; else --preview
};

std::vector<LookCase> look_cases() {
    std::vector<LookCase> cases;
    for (const std::string& name : test::openscad_scheme_names())
        for (bool render : {false, true}) cases.push_back({name, render});
    return cases;
}

class OpenScadLook : public ::testing::TestWithParam<LookCase> {};

struct Agreement {
    size_t compared = 0, cut_pixels = 0, bad = 0;
    std::string first_bad;
};

// Renders `model_text` with openscad (--preview or --render) and with csgray's cpu renderer in the
// matching look, and compares the two per pixel away from csgray's edges.
void compare_with_openscad(const std::string& model_text, const std::string& camera_flag, const std::string& scheme_name,
                           bool render_mode, Agreement& out) {
    test::TempDir dir;
    const std::string model_path = dir.file("cut.csg");
    test::write_file(model_path, model_text);
    const std::string expected_png = dir.file("openscad.png");
    std::string log;
    int rc = test::run_command(std::string("xvfb-run -a openscad ") + (render_mode ? "--render" : "--preview") +
                                   " --colorscheme=" + shell_quote(scheme_name) + " --camera=" + camera_flag +
                                   " --imgsize=" + std::to_string(kWidth) + "," + std::to_string(kHeight) + " -o " +
                                   expected_png + " " + model_path,
                               &log);
    ASSERT_EQ(rc, 0) << log;
    compare::RgbImage expected;
    ASSERT_TRUE(compare::read_png_rgb(expected_png, expected).ok);
    ASSERT_EQ(expected.width, kWidth);
    ASSERT_EQ(expected.height, kHeight);

    pipeline::LoadOptions load;
    load.fidelity = openscad::Fidelity::Faceted;  // openscad previews its own polygons
    pipeline::Model model;
    Status st = pipeline::load(model_path, load, model);
    ASSERT_TRUE(st.ok) << st.message;
    std::unique_ptr<Renderer> renderer;
    st = pipeline::create_backend("cpu", model, {}, renderer);
    ASSERT_TRUE(st.ok) << st.message;
    cli::OpenScadCameraArgs camera_args;
    camera_args.camera = camera_flag;
    Camera camera;
    st = cli::openscad_camera(camera_args, model.scene.bounds, kWidth, kHeight, camera);
    ASSERT_TRUE(st.ok) << st.message;
    ColorScheme scheme;
    st = find_color_scheme(scheme_name, scheme);
    ASSERT_TRUE(st.ok) << st.message;
    TraceStats stats;
    Frame frame;
    st = render_frame(*renderer, model.scene, camera, kWidth, kHeight, stats, frame,
                      make_look(scheme, render_mode ? LookMode::Render : LookMode::Preview));
    ASSERT_TRUE(st.ok) << st.message;

    // Edges, widened by a pixel: openscad rasterises them, csgray samples pixel centres.
    std::vector<uint8_t> edges = compare::edge_pixels(frame, camera);
    std::vector<uint8_t> near_edge(edges.size(), 0);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int nx = x + dx, ny = y + dy;
                    if (nx >= 0 && ny >= 0 && nx < kWidth && ny < kHeight && edges[size_t(ny) * kWidth + nx])
                        near_edge[size_t(y) * kWidth + x] = 1;
                }
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            size_t i = size_t(y) * kWidth + x;
            if (near_edge[i]) continue;
            ++out.compared;
            Rgb8 a = frame.color[i], b = expected.pixels[i];
            int d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            if (d > kTolerance && out.bad++ == 0)
                out.first_bad = "(" + std::to_string(x) + "," + std::to_string(y) + "): csgray " + std::to_string(a.r) +
                                "," + std::to_string(a.g) + "," + std::to_string(a.b) + " openscad " +
                                std::to_string(b.r) + "," + std::to_string(b.g) + "," + std::to_string(b.b);
            out.cut_pixels += frame.id[i] == 1 || frame.id[i] == 2;  // the model's second and third primitive
        }
}

TEST_P(OpenScadLook, MatchesOpenScadPngAwayFromEdges) {
    CSGRAY_REQUIRE_OPENSCAD();
    Agreement r;
    compare_with_openscad(kModel, kCamera, GetParam().scheme, GetParam().render, r);
    if (HasFatalFailure()) return;
    EXPECT_GT(r.compared, size_t(kWidth * kHeight / 2));
    EXPECT_GT(r.cut_pixels, 300u) << "the view shows too little of the cut faces to test them";
    // All but a handful: the faceted cylinder's facets are a few pixels wide here, and where
    // their creases fall between the two rasterisers' samples a pixel may take either facet's shade.
    EXPECT_LE(r.bad, r.compared / 500) << r.bad << " of " << r.compared << " pixels differ by more than " << kTolerance
                                       << "; first " << r.first_bad;
}

// A cutter inside a subtracted difference is subtracted twice: its faces show in the base colour
// (OpenSCAD's normal form turns A - (B - C) into A - B plus A * C), and one inside an intersection
// that is subtracted keeps the cut colour.
TEST(OpenScadLookNested, EvenlySubtractedFacesShowTheBaseColour) {
    CSGRAY_REQUIRE_OPENSCAD();
    const char* model = R"(difference() {
  cube(size = [10, 10, 10], center = true);
  difference() {
    multmatrix([[1, 0, 0, -2], [0, 1, 0, -8], [0, 0, 1, -2], [0, 0, 0, 1]]) cube(size = [8, 6, 8]);
    multmatrix([[1, 0, 0, 0], [0, 1, 0, -6], [0, 0, 1, 0], [0, 0, 0, 1]]) sphere($fn = 16, r = 2.5);
  }
  intersection() {
    multmatrix([[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, 3], [0, 0, 0, 1]]) cube(size = [4, 4, 4]);
    difference() { multmatrix([[1, 0, 0, 2], [0, 1, 0, -1], [0, 0, 1, 2], [0, 0, 0, 1]]) cube(size = [6, 6, 6]); sphere($fn = 16, r = 4.5); }
  }
}
)";
    Agreement r;
    compare_with_openscad(model, "0,0,0,55,0,25,40", "Cornfield", false, r);
    if (HasFatalFailure()) return;
    EXPECT_GT(r.cut_pixels, 300u);  // the notch's walls (primitive 1) and the sphere's (2)
    EXPECT_LE(r.bad, r.compared / 500) << r.bad << " of " << r.compared << " pixels differ; first " << r.first_bad;
}

INSTANTIATE_TEST_SUITE_P(Schemes, OpenScadLook, ::testing::ValuesIn(look_cases()), [](const auto& info) {
    return test::parameter_name(info.param.scheme) + (info.param.render ? "_render" : "_preview");
});

}  // namespace
}  // namespace csgray
