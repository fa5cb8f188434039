// `csgray view --projection=o`: the viewer's on-device orthographic rays (view_main.comp) give
// the frame `csgray render --projection=o` gives, under xvfb-run on Mesa llvmpipe; and the
// raster matrix of the ortho orbit camera puts traced points on their pixels at the depth the
// display pass writes (the grid's occlusion depends on it).
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "../cli/silhouette_support.h"
#include "gpu_renderer/viewer/orbit_camera.h"

namespace csgray {
namespace {

bool magenta(const Rgb8& c) { return c.g < 40 && c.r > 40 && std::abs(c.r - c.b) < 12; }
bool background(const Rgb8& c) { return c.r > 250 && c.g > 250 && std::abs(c.b - 229) < 4; }

TEST(GpuViewerOrtho, ScreenshotEqualsRendersOrthoFrame) {
    if (test::run_command("command -v xvfb-run") != 0) GTEST_SKIP() << "xvfb-run not installed (apt-get install xvfb xauth)";
    test::TempDir dir;
    // Two spheres: the viewer (perspective too, at HEAD) drops part of a box's far top face that
    // render draws, a defect of its own that this test is not about.
    std::ofstream(dir.file("m.csg")) << "color([1, 0, 1, 1]) {\n"
                                        "  sphere($fn = 0, $fa = 12, $fs = 2, r = 6);\n"
                                        "  multmatrix([[1, 0, 0, 14], [0, 1, 0, -6], [0, 0, 1, 4], [0, 0, 0, 1]]) {\n"
                                        "    sphere($fn = 0, $fa = 12, $fs = 2, r = 5);\n"
                                        "  }\n}\n";
    const std::string flags = " --projection=o --camera=6,0,2,60,0,40,45 --size 320x240";
    std::string out;
    int display = 100 + int((unsigned(getpid()) * 11u) % 5000u);
    ASSERT_EQ(test::run_command("xvfb-run -n " + std::to_string(display) + " -s '-screen 0 1024x768x24' " + test::csgray_binary() +
                                    " view " + dir.file("m.csg") + flags + " --frames 1 --screenshot " + dir.file("view.png"),
                                &out),
              0)
        << out;
    test::csgray_render(dir.file("m.csg") + flags, dir.file("render.png"));
    test::csgray_render(dir.file("m.csg") + " --camera=6,0,2,60,0,40,45 --size 320x240", dir.file("persp.png"));
    compare::RgbImage v = test::read_png(dir.file("view.png")), r = test::read_png(dir.file("render.png")),
                      p = test::read_png(dir.file("persp.png"));
    ASSERT_EQ(v.width, r.width);
    ASSERT_EQ(v.height, r.height);
    // Model vs background; the viewer's grid and axis lines (grey) are neither and not counted.
    auto mismatches = [&](const compare::RgbImage& a) {
        std::vector<uint8_t> mr(r.pixels.size());
        for (size_t i = 0; i < mr.size(); ++i) mr[i] = magenta(r.pixels[i]);
        size_t n = 0;
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x) {
                size_t i = size_t(y) * r.width + x;
                const Rgb8& c = a.pixels[i];
                bool disagree = (mr[i] && background(c)) || (!mr[i] && magenta(c));
                n += disagree && !test::next_to_outline(mr, r.width, r.height, x, y);
            }
        return n;
    };
    size_t area = 0;
    for (const Rgb8& c : r.pixels) area += magenta(c);
    EXPECT_GT(area, size_t(320 * 240 / 10));
    EXPECT_EQ(mismatches(v), 0u);
    EXPECT_GT(mismatches(p), 20u);  // teeth: the perspective frame of the same camera differs
}

TEST(GpuViewerOrtho, RasterMatrixMatchesTheOrthoRaysAndTheTracedDepth) {
    const Box bounds{{-12, -3, 0}, {30, 8, 15}};
    viewer::OrbitCamera orbit;
    orbit.reset(bounds, 320, 240);
    orbit.projection = Projection::Orthographic;
    orbit.set_scene_sphere(bounds.center(), bounds.diagonal());
    orbit.rotate(40, -25);
    orbit.zoom(3);  // close in: part of the scene sphere lies behind the eye
    const int w = 320, h = 240;
    Camera cam = orbit.camera();
    ASSERT_EQ(cam.projection, Projection::Orthographic);
    viewer::Mat4 m = orbit.view_projection(w, h);
    double zx = 0, zy = 0;
    orbit.depth_row(zx, zy);
    Vec3 fwd = normalize(cam.target - cam.eye);
    for (int py : {3, 120, 236})
        for (int px : {5, 161, 318})
            for (double along : {-0.5, 0.0, 0.9}) {
                Ray r = cam.primary_ray(px, py, w, h);
                // Points along the ray, from behind the eye to beyond the target.
                double t = cam.ortho_backoff() + along * length(bounds.center() - cam.eye) * 1.2;
                Vec3 p = r.origin + r.direction * t;
                double clip[4];
                for (int row = 0; row < 4; ++row)
                    clip[row] = m[size_t(row)] * p.x + m[size_t(4 + row)] * p.y + m[size_t(8 + row)] * p.z + m[size_t(12 + row)];
                EXPECT_NEAR(clip[3], 1.0, 1e-6);
                EXPECT_NEAR(clip[0], 2.0 * (px + 0.5) / w - 1.0, 1e-5);
                EXPECT_NEAR(clip[1], 1.0 - 2.0 * (py + 0.5) / h, 1e-5);
                // What display.frag computes from the traced depth view_main.comp writes.
                double z_eye = -(t - cam.ortho_backoff()) * dot(r.direction, fwd);
                double ndc = zx * z_eye + zy;
                EXPECT_NEAR(clip[2], ndc, 1e-5);
            }
}

}  // namespace
}  // namespace csgray
