// The viewer's keys, overlay, FPS line and CPU frame path, scripted with `view --keys` under
// xvfb-run (Mesa llvmpipe, so the CPU tracer draws). Expected views come from OpenSCAD 2021.01's
// sources (MainWindow::viewAngle*: object_rot per preset; --camera's rot is (90 - object_rot.x,
// -object_rot.y, -object_rot.z)) rendered by `csgray render --camera`, whose gimbal camera is
// separate code from the viewer's orbit camera.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "gpu_renderer/viewer/bitmap_font.h"
#include "gpu_renderer/viewer/key_script.h"
#include "gpu_renderer/viewer/software_gl.h"
#include "test_helpers.h"
#include "viewer_test_support.h"

namespace csgray {
namespace {

using test::Rgb;

constexpr int kW = 160, kH = 120;

// Asymmetric along every axis, so each preset shows a different picture.
std::string asymmetric_model(const test::TempDir& dir) {
    std::string path = dir.file("asym.csg");
    std::ofstream(path) << "cube(size = [10, 10, 10], center = true);\n"
                           "multmatrix([[1, 0, 0, 20], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
                           "  sphere($fn = 0, $fa = 12, $fs = 2, r = 6);\n"
                           "}\n"
                           "multmatrix([[1, 0, 0, 0], [0, 1, 0, 12], [0, 0, 1, 8], [0, 0, 0, 1]]) {\n"
                           "  cube(size = [4, 4, 4], center = true);\n"
                           "}\n";
    return path;
}

struct Shot {
    int rc = -1;
    std::string out;
    std::vector<Rgb> px;
    std::vector<double> camera;  // the printed --camera=tx,ty,tz,rx,ry,rz,d
};

Shot view(const std::string& model, const std::string& flags, const test::TempDir& dir) {
    Shot s;
    const std::string png = dir.file("view.png");
    s.rc = test::run_under_xvfb(test::csgray_binary() + " view " + model + " --size " + std::to_string(kW) + "x" +
                                    std::to_string(kH) + " --frames 1 --force --screenshot " + png + " " + flags,
                                &s.out);
    int w = 0, h = 0;
    if (s.rc == 0 && (!test::read_png_rgb(png, w, h, s.px) || w != kW || h != kH)) s.px.clear();
    std::smatch m;
    if (std::regex_search(s.out, m, std::regex("camera --camera=([-0-9.e+,]+)"))) {
        std::stringstream items(m[1].str());
        for (std::string v; std::getline(items, v, ',');) s.camera.push_back(std::atof(v.c_str()));
    }
    return s;
}

std::vector<Rgb> render(const std::string& model, const std::string& flags, const test::TempDir& dir) {
    const std::string png = dir.file("render.png");
    std::string out;
    std::vector<Rgb> px;
    int w = 0, h = 0;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " render " + model + " --renderer cpu --size " +
                                    std::to_string(kW) + "x" + std::to_string(kH) + " --force -o " + png + " " + flags,
                                &out),
              0)
        << out;
    EXPECT_TRUE(test::read_png_rgb(png, w, h, px)) << out;
    return px;
}

// Pixels where some channel differs by more than `tol`.
size_t differing(const std::vector<Rgb>& a, const std::vector<Rgb>& b, int tol = 8) {
    if (a.size() != b.size()) return std::max(a.size(), b.size());
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i)
        n += std::abs(a[i].r - b[i].r) > tol || std::abs(a[i].g - b[i].g) > tol || std::abs(a[i].b - b[i].b) > tol;
    return n;
}

// Same picture: all but the odd silhouette pixel (the two cameras' rays agree to rounding).
constexpr size_t kEdgeSlack = kW * kH / 200;

std::string camera_flag(const std::vector<double>& c, double rx, double rz) {
    char flag[256];
    std::snprintf(flag, sizeof flag, "--camera=%.9g,%.9g,%.9g,%.9g,0,%.9g,%.9g", c[0], c[1], c[2], rx, rz, c[6]);
    return flag;
}

double angle_diff(double a, double b) { return std::fabs(std::remainder(a - b, 360.0)); }

// The overlay and the grid are not in render's image: I and Ctrl+2 take them off.
const std::string kBare = "i,ctrl+2";

TEST(ViewerCpuPath, FirstFrameEqualsRendersCpuPngAndSaysWhyItRuns) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot s = view(model, "--keys " + kBare, dir);
    ASSERT_EQ(s.rc, 0) << s.out;
    ASSERT_FALSE(s.px.empty()) << s.out;
    EXPECT_NE(s.out.find("tracing on the CPU"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("software rasterizer"), std::string::npos) << s.out;
    std::vector<Rgb> r = render(model, "", dir);
    EXPECT_LE(differing(s.px, r), kEdgeSlack);
    EXPECT_LE(differing(s.px, r, 2), kEdgeSlack * 2);
    // The first view is OpenSCAD's default angles.
    ASSERT_EQ(s.camera.size(), 7u) << s.out;
    EXPECT_NEAR(s.camera[3], 55, 1e-9);
    EXPECT_NEAR(s.camera[5], 25, 1e-9);
}

// `#` and `%` as render draws them (translucent red and grey), on the CPU frame path.
TEST(ViewerCpuPath, DrawsHighlightAndBackgroundAsRenderDoes) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = dir.file("mods.csg"), plain = dir.file("plain.csg");
    test::write_file(model, "cube(size = [10, 10, 10], center = true);\n"
                            "%multmatrix([[1, 0, 0, 12], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [6, 6, 6], center = true);\n"
                            "#multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 7], [0, 0, 0, 1]]) sphere($fn = 0, $fa = 12, $fs = 2, r = 3);\n");
    test::write_file(plain, "cube(size = [10, 10, 10], center = true);\n"
                            "multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 7], [0, 0, 0, 1]]) sphere($fn = 0, $fa = 12, $fs = 2, r = 3);\n");
    Shot s = view(model, "--keys " + kBare, dir);
    ASSERT_EQ(s.rc, 0) << s.out;
    const std::vector<Rgb> expected = render(model, "", dir);
    // The same camera for both (render fits the model alone; so does the viewer).
    EXPECT_GT(differing(expected, render(plain, "", dir)), size_t(kW * kH / 100)) << "the modifiers must show";
    EXPECT_LE(differing(s.px, expected), kEdgeSlack);
}

TEST(ViewerKeys, Ctrl2HidesTheAxesAndGrid) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot with_grid = view(model, "--keys i", dir);
    Shot without = view(model, "--keys i,ctrl+2", dir);
    ASSERT_EQ(with_grid.rc, 0) << with_grid.out;
    ASSERT_EQ(without.rc, 0) << without.out;
    std::vector<Rgb> r = render(model, "", dir);
    EXPECT_GT(differing(with_grid.px, r), 100u) << "the grid is missing";
    EXPECT_LE(differing(without.px, r), kEdgeSlack);
}

// P switches to render's orthographic view of the same framing, and a second P back.
TEST(ViewerKeys, PTogglesTheOrthogonalView) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot ortho = view(model, "--keys " + kBare + ",p", dir);
    Shot back = view(model, "--keys " + kBare + ",p,p", dir);
    ASSERT_EQ(ortho.rc, 0) << ortho.out;
    ASSERT_EQ(back.rc, 0) << back.out;
    const std::vector<Rgb> expected = render(model, "--projection=o", dir), perspective = render(model, "", dir);
    EXPECT_GT(differing(expected, perspective), size_t(kW * kH / 50)) << "the views must differ for the test to mean anything";
    EXPECT_LE(differing(ortho.px, expected), kEdgeSlack);
    EXPECT_LE(differing(back.px, perspective), kEdgeSlack);
}

// A preset key gives OpenSCAD's rotation for it and keeps the target and distance.
void expect_preset(const std::string& key, double rx, double rz) {
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot s = view(model, "--keys " + kBare + "," + key, dir);
    ASSERT_EQ(s.rc, 0) << s.out;
    ASSERT_EQ(s.camera.size(), 7u) << s.out;
    EXPECT_LT(angle_diff(s.camera[3], rx), 1e-6) << s.out;
    EXPECT_LT(angle_diff(s.camera[5], rz), 1e-6) << s.out;
    std::vector<Rgb> expected = render(model, camera_flag(s.camera, rx, rz), dir);
    EXPECT_LE(differing(s.px, expected), kEdgeSlack);
    // The expected picture is not the default one, so a key that did nothing would fail.
    if (angle_diff(rx, 55) > 1 || angle_diff(rz, 25) > 1) {
        EXPECT_GT(differing(expected, render(model, camera_flag(s.camera, 55, 25), dir)), size_t(kW * kH / 50));
    }
}

// OpenSCAD: Top object_rot (90, 0, 0), Bottom (270, 0, 0), Left (0, 0, 90), Right (0, 0, 270),
// Front (0, 0, 0), Back (0, 0, 180), Diagonal (35, 0, -25).
TEST(ViewerKeys, Ctrl4IsOpenscadsTopView) { SKIP_WITHOUT_XVFB(); expect_preset("ctrl+4", 0, 0); }
TEST(ViewerKeys, Ctrl5IsOpenscadsBottomView) { SKIP_WITHOUT_XVFB(); expect_preset("ctrl+5", -180, 0); }
TEST(ViewerKeys, Ctrl6IsOpenscadsLeftView) { SKIP_WITHOUT_XVFB(); expect_preset("ctrl+6", 90, -90); }
TEST(ViewerKeys, Ctrl7IsOpenscadsRightView) { SKIP_WITHOUT_XVFB(); expect_preset("ctrl+7", 90, -270); }
TEST(ViewerKeys, Ctrl8IsOpenscadsFrontView) { SKIP_WITHOUT_XVFB(); expect_preset("ctrl+8", 90, 0); }
TEST(ViewerKeys, Ctrl9IsOpenscadsBackView) { SKIP_WITHOUT_XVFB(); expect_preset("ctrl+9", 90, -180); }
TEST(ViewerKeys, Ctrl0IsOpenscadsDiagonalView) { SKIP_WITHOUT_XVFB(); expect_preset("ctrl+4,ctrl+0", 55, 25); }
TEST(ViewerKeys, PlainDigitsAreThePresetsToo) { SKIP_WITHOUT_XVFB(); expect_preset("ctrl+4,6", 90, -90); }

TEST(ViewerKeys, CCentresOnTheOriginKeepingAnglesAndDistance) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot before = view(model, "--keys " + kBare, dir);
    Shot s = view(model, "--keys " + kBare + ",c", dir);
    ASSERT_EQ(s.rc, 0) << s.out;
    ASSERT_EQ(s.camera.size(), 7u) << s.out;
    ASSERT_EQ(before.camera.size(), 7u) << before.out;
    // The model's centre is off the origin, so centring moves the view.
    EXPECT_GT(std::fabs(before.camera[0]) + std::fabs(before.camera[1]) + std::fabs(before.camera[2]), 1.0);
    std::vector<double> origin = before.camera;
    origin[0] = origin[1] = origin[2] = 0;
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(s.camera[size_t(i)], origin[size_t(i)], 1e-6) << i;
    EXPECT_LE(differing(s.px, render(model, camera_flag(origin, 55, 25), dir)), kEdgeSlack);
}

TEST(ViewerKeys, CtrlBracketsZoomInAndOutKeepingTheView) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot fitted = view(model, "--keys " + kBare, dir);
    Shot in = view(model, "--keys ctrl+]", dir);
    Shot out = view(model, "--keys ctrl+[", dir);
    for (const Shot* s : {&fitted, &in, &out}) ASSERT_EQ(s->camera.size(), 7u) << s->out;
    EXPECT_LT(in.camera[6], fitted.camera[6]);
    EXPECT_GT(out.camera[6], fitted.camera[6]);
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(in.camera[size_t(i)], fitted.camera[size_t(i)], 1e-6) << i;
        EXPECT_NEAR(out.camera[size_t(i)], fitted.camera[size_t(i)], 1e-6) << i;
    }
}

// View All: back to the fitted distance and target (render's default view) from a zoomed one.
TEST(ViewerKeys, FAndCtrlShiftVViewAll) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    std::vector<Rgb> fitted = render(model, "", dir);
    Shot zoomed = view(model, "--keys " + kBare + ",ctrl+[,ctrl+[", dir);
    EXPECT_GT(differing(zoomed.px, fitted), size_t(kW * kH / 50));
    for (const char* keys : {",ctrl+[,ctrl+[,f", ",ctrl+],ctrl+shift+v"}) {
        Shot s = view(model, "--keys " + kBare + keys, dir);
        ASSERT_EQ(s.rc, 0) << s.out;
        EXPECT_LE(differing(s.px, fitted), kEdgeSlack) << keys;
    }
}

TEST(ViewerKeys, RResetsToTheFirstView) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot s = view(model, "--keys " + kBare + ",ctrl+4,c,ctrl+],r", dir);
    ASSERT_EQ(s.rc, 0) << s.out;
    EXPECT_LE(differing(s.px, render(model, "", dir)), kEdgeSlack);
}

TEST(ViewerKeys, OTogglesTheOptimizer) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    Shot s = view(asymmetric_model(dir), "--keys o", dir);
    ASSERT_EQ(s.rc, 0) << s.out;
    const size_t optimized = s.out.find("(optimized)"), written = s.out.find("(as written)");
    ASSERT_NE(written, std::string::npos) << s.out;
    EXPECT_LT(optimized, written) << s.out;
}

// The status line is in the top rows only (it never covers the picture's middle).
TEST(ViewerKeys, IHidesTheOverlay) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot plain = view(model, "--keys ctrl+2", dir);
    Shot none = view(model, "--keys ctrl+2,i", dir);
    for (const Shot* s : {&plain, &none}) ASSERT_FALSE(s->px.empty()) << s->out;
    EXPECT_GT(differing(plain.px, none.px, 2), 100u);
    size_t below = 0;
    for (int y = 20; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Rgb &a = plain.px[size_t(y) * kW + x], &b = none.px[size_t(y) * kW + x];
            below += a.r != b.r || a.g != b.g || a.b != b.b;
        }
    EXPECT_EQ(below, 0u);
    EXPECT_LE(differing(none.px, render(model, "", dir)), kEdgeSlack);
}

// The key help is many lines under the status line: it covers much of a small window.
TEST(ViewerKeys, QuestionMarkShowsTheKeyHelp) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    const std::string model = asymmetric_model(dir);
    Shot help = view(model, "--keys ctrl+2,?", dir);
    ASSERT_FALSE(help.px.empty()) << help.out;
    size_t below = 0;  // changed pixels under the status line, against render's picture
    std::vector<Rgb> r = render(model, "", dir);
    for (int y = 20; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Rgb &a = help.px[size_t(y) * kW + x], &b = r[size_t(y) * kW + x];
            below += std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) > 24;
        }
    EXPECT_GT(below, size_t(kW * kH / 5));
    Shot twice = view(model, "--keys ctrl+2,?,?,i", dir);  // ? again hides it
    EXPECT_LE(differing(twice.px, r), kEdgeSlack);
}

TEST(ViewerKeys, QAndEscQuit) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    for (const char* key : {"q", "esc"}) {
        std::string out;
        // Without the key this would draw a million frames.
        int rc = test::run_under_xvfb(test::csgray_binary() + " view " + asymmetric_model(dir) +
                                          " --size 64x48 --frames 1000000 --keys " + key,
                                      &out);
        EXPECT_EQ(rc, 0) << out;
        EXPECT_EQ(out.find("frames in"), std::string::npos) << out;
    }
}

TEST(ViewerFps, FramesPrintsAParsableFpsLine) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    std::string out;
    ASSERT_EQ(test::run_under_xvfb(test::csgray_binary() + " view " + asymmetric_model(dir) +
                                       " --size 160x120 --frames 4 --spin 10",
                                   &out),
              0)
        << out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        out, m, std::regex(R"(csgray view: (\d+) frames in ([0-9.]+) s: ([0-9.]+) FPS \((cpu|gpu); [^;]+; (\d+) coarse at (\d+)x(\d+)\))")))
        << out;
    EXPECT_EQ(std::stoi(m[1]), 3);  // the first frame is not counted
    EXPECT_GT(std::stod(m[2]), 0.0);
    // FPS = frames / seconds, to the printed digits: seconds to 0.0005 and FPS to 0.05, so the
    // product is off by up to 0.0005 FPS + 0.05 s (three fast frames of 5.6 ms print as 0.006 s).
    const double seconds = std::stod(m[2]), fps = std::stod(m[3]);
    EXPECT_NEAR(fps * seconds, 3.0, 0.0005 * fps + 0.05 * seconds + 1e-9);
    EXPECT_EQ(m[4], "cpu");
    // Spinning frames are coarse while the view moves; the last one is full resolution.
    EXPECT_EQ(std::stoi(m[5]), 2);
    EXPECT_LT(std::stoi(m[6]), 160);
}

TEST(ViewerKeyScript, ParsesModifiersAndRefusesUnknownKeys) {
    std::vector<viewer::KeyPress> keys;
    ASSERT_TRUE(viewer::parse_keys("ctrl+4,?,F,Ctrl+Shift+V,esc,ctrl+]", keys).ok);
    ASSERT_EQ(keys.size(), 6u);
    EXPECT_EQ(keys[0].key, 52);  // GLFW_KEY_4 is its ASCII code
    EXPECT_EQ(keys[0].mods, 2);  // GLFW_MOD_CONTROL
    EXPECT_EQ(keys[1].codepoint, unsigned('?'));
    EXPECT_EQ(keys[2].key, 70);  // GLFW_KEY_F
    EXPECT_EQ(keys[3].mods, 3);  // control | shift
    EXPECT_EQ(keys[4].key, 256);  // GLFW_KEY_ESCAPE
    EXPECT_EQ(keys[5].key, 93);   // GLFW_KEY_RIGHT_BRACKET
    for (const char* bad : {"", "ctrl+", "ctrl+x4", "4,,5", "shift+?", "f1"})
        EXPECT_FALSE(viewer::parse_keys(bad, keys).ok) << bad;
    // Refused before a window opens: no X server needed.
    std::string out;
    EXPECT_EQ(test::run_command("env -u DISPLAY " + test::csgray_binary() + " view " +
                                    test::source_path("examples/openscad/CSG.csg") + " --frames 1 --keys ctrl+x4",
                                &out),
              3)  // README's exit codes: the command line is wrong
        << out;
    EXPECT_NE(out.find("ctrl+x4"), std::string::npos) << out;
}

// Refused before a window opens (no X server here), naming the flag.
TEST(ViewerFlags, BadRendererCoarseAndSpinAreUsageErrors) {
    const std::string view = "env -u DISPLAY " + test::csgray_binary() + " view " +
                             test::source_path("examples/openscad/CSG.csg") + " ";
    for (const char* flags : {"--renderer vulkan --frames 1", "--coarse -1 --frames 1", "--coarse 65 --frames 1",
                              "--spin 5"}) {
        std::string out;
        EXPECT_EQ(test::run_command(view + flags, &out), 3) << flags << "\n" << out;
        const std::string flag = std::string(flags).substr(0, std::string(flags).find(' '));
        EXPECT_NE(out.find(flag), std::string::npos) << flags << "\n" << out;
    }
}

TEST(ViewerSoftwareGl, NamesMesaAndSwiftshaderButNotHardware) {
    // GL_RENDERER strings as the drivers report them.
    EXPECT_TRUE(viewer::is_software_rasterizer("llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(viewer::is_software_rasterizer("softpipe"));
    EXPECT_TRUE(viewer::is_software_rasterizer("Google SwiftShader"));
    EXPECT_TRUE(viewer::is_software_rasterizer("Mesa X11 Software Rasterizer"));
    EXPECT_FALSE(viewer::is_software_rasterizer("NVIDIA GeForce RTX 3080/PCIe/SSE2"));
    EXPECT_FALSE(viewer::is_software_rasterizer("AMD Radeon RX 6800 XT (navi21, LLVM 15.0.6, DRM 3.49, 6.1.0)"));
    EXPECT_FALSE(viewer::is_software_rasterizer("Mesa Intel(R) UHD Graphics 620 (KBL GT2)"));
}

TEST(ViewerBitmapFont, GlyphsFitFiveColumnsAndTellTheOverlaysCharactersApart) {
    const std::string chars = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ.,:;-+/()[]?|%=";
    std::vector<std::string> seen;
    for (char c : chars) {
        std::string bits;
        int lit = 0;
        for (int r = 0; r < viewer::kGlyphHeight; ++r) {
            const uint8_t row = viewer::glyph_row(c, r);
            EXPECT_EQ(row & ~0x1F, 0) << c;
            lit += __builtin_popcount(row);
            bits += char(row);
        }
        EXPECT_GT(lit, 0) << c;
        for (size_t i = 0; i < seen.size(); ++i) EXPECT_NE(bits, seen[i]) << c << " looks like " << chars[i];
        seen.push_back(bits);
    }
    // Lower case is drawn as upper case; a character without a glyph is not blank.
    for (int r = 0; r < viewer::kGlyphHeight; ++r) EXPECT_EQ(viewer::glyph_row('a', r), viewer::glyph_row('A', r));
    int lit = 0;
    for (int r = 0; r < viewer::kGlyphHeight; ++r) lit += viewer::glyph_row('\x7f', r) != 0;
    EXPECT_GT(lit, 0);
    // The text image: one cell per character plus its margins, opaque white where a glyph is lit.
    viewer::TextImage img = viewer::render_text({"AB", "C"}, 2);
    EXPECT_EQ(img.width, (2 * viewer::kCellWidth + 6) * 2);
    EXPECT_EQ(img.rgba.size(), size_t(img.width) * img.height * 4);
}

}  // namespace
}  // namespace csgray
