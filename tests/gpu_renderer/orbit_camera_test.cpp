// The viewer's camera math, without GL: its first view is `csgray render`'s default view, and its
// raster matrix puts every traced point on the pixel its ray came from at the depth the display
// pass writes for it, which is what makes the grid and the traced surface occlude each other.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gpu_renderer/viewer/orbit_camera.h"

namespace csgray {
namespace {

const Box kBounds{{-12, -3, 0}, {30, 8, 15}};

TEST(GpuViewerCamera, FirstViewIsTheRenderDefault) {
    viewer::OrbitCamera orbit;
    orbit.reset(kBounds, 320, 240);
    Camera a = orbit.camera(), b = fit_camera(kBounds, 320, 240);
    for (int y : {0, 119, 239})
        for (int x : {0, 160, 319}) {
            Ray ra = a.primary_ray(x, y, 320, 240), rb = b.primary_ray(x, y, 320, 240);
            EXPECT_NEAR(length(ra.origin - rb.origin), 0, 1e-9);
            EXPECT_NEAR(length(ra.direction - rb.direction), 0, 1e-12);
        }
}

TEST(GpuViewerCamera, RasterMatrixMatchesTheRaysAndTheTracedDepth) {
    viewer::OrbitCamera orbit;
    orbit.reset(kBounds, 320, 240);
    orbit.set_scene_sphere(kBounds.center(), kBounds.diagonal());
    orbit.rotate(40, -25);  // away from the default, past nothing special
    orbit.pan(13, 7, 240);
    orbit.zoom(2);
    const int w = 320, h = 240;
    Camera cam = orbit.camera();
    viewer::Mat4 m = orbit.view_projection(w, h);
    double n = 0, f = 0;
    orbit.depth_range(n, f);
    Vec3 fwd = normalize(cam.target - cam.eye);
    for (int py : {3, 120, 236})
        for (int px : {5, 161, 318}) {
            Ray r = cam.primary_ray(px, py, w, h);
            double t = length(kBounds.center() - cam.eye);  // a point well inside near..far
            Vec3 p = r.origin + r.direction * t;
            double clip[4];
            for (int row = 0; row < 4; ++row)
                clip[row] = m[size_t(row)] * p.x + m[size_t(4 + row)] * p.y + m[size_t(8 + row)] * p.z + m[size_t(12 + row)];
            EXPECT_NEAR(clip[0] / clip[3], 2.0 * (px + 0.5) / w - 1.0, 1e-5);
            EXPECT_NEAR(clip[1] / clip[3], 1.0 - 2.0 * (py + 0.5) / h, 1e-5);
            // What display.frag computes from the traced view depth.
            double z_eye = -t * dot(r.direction, fwd);
            double ndc = (((f + n) / (n - f)) * z_eye + 2 * f * n / (n - f)) / -z_eye;
            EXPECT_NEAR(clip[2] / clip[3], ndc, 1e-5);
            EXPECT_GT(ndc, -1.0);
            EXPECT_LT(ndc, 1.0);
        }
}

// `view --camera`: the orbit takes over a camera whose up lies in the vertical plane through the
// view (OpenSCAD's gimbal and eye/center cameras), ray for ray, straight down included.
TEST(GpuViewerCamera, LookReproducesAnUprightCameraRayForRay) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-50, 50);
    int checked = 0;
    for (int i = 0; i < 200; ++i) {
        Camera c;
        c.target = {u(rng), u(rng), u(rng)};
        c.eye = c.target + Vec3{u(rng), u(rng), u(rng)};
        c.fov_degrees = 10 + (u(rng) + 50) / 2;
        if (i == 0) c.eye = c.target + Vec3{0, 0, 30}, c.up = {0.6, 0.8, 0};  // straight down
        // Upright: the up vector in the vertical plane through the view, as OpenSCAD's are.
        Vec3 f = normalize(c.target - c.eye);
        if (i > 0) {
            if (std::hypot(f.x, f.y) < 1e-3) continue;
            c.up = normalize(Vec3{0, 0, 1} - f * f.z);
        }
        viewer::OrbitCamera orbit;
        orbit.look(c);
        Camera back = orbit.camera();
        for (int y : {0, 99, 199})
            for (int x : {0, 150, 299}) {
                Ray a = c.primary_ray(x, y, 300, 200), b = back.primary_ray(x, y, 300, 200);
                ASSERT_NEAR(length(a.origin - b.origin), 0, 1e-9 * (1 + length(c.eye))) << i;
                ASSERT_NEAR(length(a.direction - b.direction), 0, 1e-9) << i;
            }
        ++checked;
    }
    EXPECT_GT(checked, 190);
}

TEST(GpuViewerCamera, NeverDegeneratesOverThePole) {
    viewer::OrbitCamera orbit;
    orbit.reset(kBounds, 320, 240);
    for (int i = 0; i < 100; ++i) {
        orbit.rotate(7, 9);
        EXPECT_TRUE(orbit.camera().validate().ok) << i;
    }
}

}  // namespace
}  // namespace csgray
