// core/camera.h's two projections, against numbers worked out by hand from the pixel convention
// and OpenSCAD's glOrtho framing (GLView::setupCamera: half height d tan(fov/2), near plane
// 100 d behind the eye), not from the camera's own code.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/camera.h"

namespace csgray {
namespace {

// Eye 10 behind the origin looking along +y, fov 90 (tan 45 = 1): at the target the view is
// 20 high; a 4x2 image is 40 x 20 there, each pixel 10 x 10.
Camera square_camera(Projection p) {
    Camera c;
    c.eye = {0, -10, 0};
    c.target = {0, 0, 0};
    c.up = {0, 0, 1};
    c.fov_degrees = 90;
    c.projection = p;
    return c;
}

// Where the ray crosses the plane y = 0 (the target's plane).
Vec3 at_target_plane(const Ray& r) {
    double t = (0 - r.origin.y) / r.direction.y;
    return r.origin + r.direction * t;
}

TEST(Camera, BothProjectionsCrossTheTargetPlaneAtThePixelCentres) {
    for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
        Camera c = square_camera(p);
        for (int py = 0; py < 2; ++py)
            for (int px = 0; px < 4; ++px) {
                // Pixel centres: x = -15, -5, 5, 15 left to right; z = 5, -5 top to bottom.
                Vec3 want{-15.0 + 10 * px, 0, 5.0 - 10 * py};
                Vec3 got = at_target_plane(c.primary_ray(px, py, 4, 2));
                EXPECT_NEAR(length(got - want), 0, 1e-12) << int(p) << " pixel " << px << "," << py;
            }
    }
}

TEST(Camera, OrthographicRaysAreParallelAndStart100DistancesBehindTheEye) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-50, 50);
    for (int k = 0; k < 50; ++k) {
        Camera c;
        c.eye = {u(rng), u(rng), u(rng)};
        c.target = {u(rng), u(rng), u(rng)};
        c.up = {u(rng), u(rng), u(rng)};
        c.fov_degrees = 10 + std::fabs(u(rng));
        c.projection = Projection::Orthographic;
        if (!c.validate().ok) continue;
        Vec3 d = c.target - c.eye;
        double dist = std::sqrt(dot(d, d));
        Vec3 f = d / dist;
        for (int px : {0, 7, 63})
            for (int py : {0, 30, 47}) {
                Ray r = c.primary_ray(px, py, 64, 48);
                EXPECT_NEAR(length(r.direction - f), 0, 1e-12);
                // On the plane 100 d behind the eye (OpenSCAD's near plane)...
                EXPECT_NEAR(dot(r.origin - c.eye, f), -100 * dist, 1e-9 * dist);
                // ...and within the view's half height and width of the axis.
                Vec3 off = r.origin - c.eye - f * dot(r.origin - c.eye, f);
                double half_h = dist * std::tan(c.fov_degrees * M_PI / 360);
                EXPECT_LT(length(off), half_h * std::hypot(1.0, 64.0 / 48.0) + 1e-9);
            }
    }
}

TEST(Camera, OrthographicViewIsAsHighAsThePerspectiveViewAtTheTarget) {
    // Two pixels a row apart in a 1-pixel-wide, H-high image are 2 d tan(fov/2) / H apart.
    Camera c = square_camera(Projection::Orthographic);
    c.fov_degrees = 60;
    const int h = 10;
    Ray a = c.primary_ray(0, 0, 1, h), b = c.primary_ray(0, h - 1, 1, h);
    EXPECT_NEAR(a.origin.z - b.origin.z, 2 * 10 * std::tan(M_PI / 6) * (h - 1) / h, 1e-12);
    EXPECT_NEAR(c.ortho_half_height(), 10 * std::tan(M_PI / 6), 1e-12);
}

TEST(Camera, ProjectionSwitchKeepsTheViewAndGoesBackExactly) {
    Camera p = square_camera(Projection::Perspective);
    p.eye = {3, -7, 4};
    Camera o = with_projection(p, Projection::Orthographic);
    EXPECT_EQ(o.projection, Projection::Orthographic);
    Camera back = with_projection(o, Projection::Perspective);
    EXPECT_EQ(back.projection, Projection::Perspective);
    for (int px : {0, 5, 9}) {
        Ray r0 = p.primary_ray(px, 3, 10, 8), r1 = back.primary_ray(px, 3, 10, 8);
        EXPECT_EQ(r0.origin.x, r1.origin.x);
        EXPECT_EQ(r0.direction.y, r1.direction.y);
    }
    // The centre ray is the same line in both projections.
    Ray pc = p.primary_ray(0, 0, 1, 1), oc = o.primary_ray(0, 0, 1, 1);
    EXPECT_NEAR(length(cross(oc.origin - pc.origin, pc.direction)), 0, 1e-9);
}

TEST(Camera, ParsesOpenScadsProjectionWords) {
    Projection p = Projection::Perspective;
    for (const char* w : {"o", "ortho", "orthogonal"}) {
        p = Projection::Perspective;
        EXPECT_TRUE(parse_projection(w, p)) << w;
        EXPECT_EQ(p, Projection::Orthographic) << w;
    }
    for (const char* w : {"p", "perspective"}) {
        p = Projection::Orthographic;
        EXPECT_TRUE(parse_projection(w, p)) << w;
        EXPECT_EQ(p, Projection::Perspective) << w;
    }
    for (const char* w : {"", "O", "orthographic", "persp", "x"}) EXPECT_FALSE(parse_projection(w, p)) << w;
}

}  // namespace
}  // namespace csgray
