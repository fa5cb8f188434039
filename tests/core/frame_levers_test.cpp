// Issue 22's frame-level speedups must not move a bit: the precomputed primary rays against
// Camera::primary_ray, the libm-free rounding against std::lround, and whole frames against a
// frame assembled here the unoptimised way (primary_ray per pixel, the oracle's hits, lround).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/flatten.h"
#include "core/render_frame.h"
#include "core/surface_color.h"
#include "cpu_reference/embree_renderer.h"
#include "oracle/oracle_renderer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

bool same_bits(const Ray& a, const Ray& b) { return std::memcmp(&a, &b, sizeof(Ray)) == 0; }

Camera random_camera(std::mt19937_64& rng, Projection p) {
    Camera c;
    c.eye = {test::uniform(rng, -50, 50), test::uniform(rng, -50, 50), test::uniform(rng, -50, 50)};
    c.target = c.eye + test::random_unit(rng) * test::uniform(rng, 0.01, 300);
    c.up = test::random_unit(rng);
    c.fov_degrees = test::uniform(rng, 1, 170);
    c.projection = p;
    return c;
}

TEST(PrimaryRays, EveryPixelHasPrimaryRaysBits) {
    std::mt19937_64 rng(2201);
    const int sizes[][2] = {{1, 1}, {7, 3}, {3, 7}, {64, 36}, {1280, 720}};
    for (Projection p : {Projection::Perspective, Projection::Orthographic})
        for (const auto& s : sizes)
            for (int k = 0; k < (s[0] == 1280 ? 1 : 6); ++k) {
                Camera c = random_camera(rng, p);
                const PrimaryRays rays(c, s[0], s[1]);
                size_t differ = 0;
                for (int y = 0; y < s[1]; ++y)
                    for (int x = 0; x < s[0]; ++x) differ += !same_bits(rays(x, y), c.primary_ray(x, y, s[0], s[1]));
                EXPECT_EQ(differ, 0u) << "projection " << int(p) << " size " << s[0] << "x" << s[1];
            }
}

// What preview_shade computed before it lost its lround.
Rgb8 shade_with_lround(const kernel::vec4& color, Vec3 normal, Vec3 light) {
    double len = std::sqrt(dot(normal, normal));
    double k = 0.2 + (len > 0 ? std::fabs(dot(normal, light)) / len : 0.0);
    auto channel = [&](float c) { return uint8_t(std::clamp(std::lround(255.0 * c * k), 0l, 255l)); };
    return {channel(color.x), channel(color.y), channel(color.z)};
}

bool same(Rgb8 a, Rgb8 b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(PreviewShade, RoundsAsLroundDidIncludingHalves) {
    std::mt19937_64 rng(2202);
    size_t differ = 0, cases = 0;
    auto check = [&](kernel::vec4 c, Vec3 n, Vec3 l) {
        ++cases;
        if (!same(preview_shade(c, n, l), shade_with_lround(c, n, l))) ++differ;
    };
    // Random colours (also outside [0, 1], as a file's color() may give), normals and lights.
    for (int i = 0; i < 200000; ++i) {
        auto ch = [&] { return float(test::uniform(rng, -0.2, 1.3)); };
        check({ch(), ch(), ch(), 1}, test::random_unit(rng) * test::uniform(rng, 0, 2), test::random_unit(rng));
    }
    // 255 c k on and next to every half: c = 1, n = x, so k = 0.2 + |l.x| steps across j + 0.5.
    for (int j = -1; j <= 256; ++j)
        for (int step = -3; step <= 3; ++step) {
            double lx = (j + 0.5) / 255.0 - 0.2;
            for (int s = 0; s < std::abs(step); ++s) lx = std::nextafter(lx, step > 0 ? 10.0 : -10.0);
            check({1, 0.5f, 1, 1}, {1, 0, 0}, {lx, 0, 0});
        }
    // Colour channels that are themselves halves of 1/255 steps, and the zero normal.
    for (int j = 0; j <= 510; ++j) check({float(j / 510.0), float(j / 255.0), 0, 1}, {0, 0, 0}, {1, 0, 0});
    // NaN, infinities and colours past long's range, where lround itself gave up.
    check({NAN, INFINITY, -INFINITY, 1}, {0, 0, 1}, {0, 0, 1});
    check({1e30f, -1e30f, 3e16f, 1}, {0, 0, 1}, {0, 0, 1});
    check({4e16f, 1e17f, 255.f, 1}, {0, 0, 1}, {0, 0, 0});
    EXPECT_EQ(differ, 0u) << "of " << cases;
}

// The frame as FrameRenderer made it before issue 22: Camera::primary_ray per pixel, the
// renderer's hits, Frame::resize's misses, background_row per pixel, lround shading.
Frame reference_frame(Renderer& r, const FlatScene& scene, const Camera& camera, int w, int h, const Look& look) {
    Frame f;
    f.resize(w, h);
    std::vector<Ray> rays;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) rays.push_back(camera.primary_ray(x, y, w, h));
    std::vector<RayHit> hits = test::trace_with(r, rays);
    Vec3 light = preview_light(camera);
    for (size_t i = 0; i < hits.size(); ++i) {
        if (!hits[i].hit()) {
            f.color[i] = background_row(look, int(i / w), h);
            continue;
        }
        f.depth[i] = float(hits[i].t);
        f.normal[i] = hits[i].normal;
        f.id[i] = hits[i].id;
        f.color[i] = shade_with_lround(surface_color(look, scene, hits[i]), hits[i].normal, light);
    }
    return f;
}

void expect_same_frame(const Frame& a, const Frame& b) {
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    size_t differ = 0;
    for (size_t i = 0; i < a.color.size(); ++i)
        differ += !same(a.color[i], b.color[i]) || std::memcmp(&a.depth[i], &b.depth[i], 4) != 0 ||
                  std::memcmp(&a.normal[i], &b.normal[i], sizeof(Vec3)) != 0 || a.id[i] != b.id[i];
    EXPECT_EQ(differ, 0u) << "of " << a.color.size() << " pixels";
}

TEST(FrameLevers, FramesMatchThePerPixelPathOnTheOracle) {
    // The oracle shares no code with the CPU tracer; the frame around it is what changed.
    for (uint64_t seed : {2203u, 2204u, 2205u}) {
        FlatScene s = flatten(test::random_tree(seed));
        OracleRenderer oracle(s);
        Look look;
        look.background = {10, 20, 30};
        look.background_bottom = {200, 100, 50};  // a gradient, so every row's colour differs
        // One batch, bands of one row (7 rays round up to a row) and of two rows with a short last band.
        for (size_t band_rays : {size_t(0), size_t(7), size_t(100)})
        for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
            Camera cam = fit_camera(s.bounds, 48, 27);
            cam.projection = p;
            FrameRenderer fr(band_rays);
            TraceStats st;
            // Twice through one FrameRenderer: the second frame reuses the first's buffers.
            for (int round = 0; round < 2; ++round) {
                Camera c = cam;
                if (round == 1) c.eye = c.eye + Vec3{0.3, -0.2, 0.1};
                ASSERT_TRUE(fr.render(oracle, s, c, 48, 27, st, look).ok);
                expect_same_frame(fr.frame(), reference_frame(oracle, s, c, 48, 27, look));
            }
            EXPECT_EQ(st.rays, 2u * 48 * 27);  // every pixel traced once a frame, bands or not
        }
        // render_frame, the one-shot path (bands of 2^17 rays: here one).
        Camera cam = fit_camera(s.bounds, 48, 27);
        Frame f;
        TraceStats st;
        ASSERT_TRUE(render_frame(oracle, s, cam, 48, 27, st, f, look).ok);
        expect_same_frame(f, reference_frame(oracle, s, cam, 48, 27, look));
    }
}

TEST(FrameLevers, BandsOfTheOneShotPathMatchTheWholeFrame) {
    // 640x480 through render_frame (bands of 204 rows, the last one short) against one batch.
    FlatScene s = flatten(test::random_tree(2206));
    EmbreeRenderer cpu(s);
    Camera cam = fit_camera(s.bounds, 640, 480);
    Frame banded;
    TraceStats st;
    ASSERT_TRUE(render_frame(cpu, s, cam, 640, 480, st, banded).ok);
    FrameRenderer whole;
    ASSERT_TRUE(whole.render(cpu, s, cam, 640, 480, st).ok);
    expect_same_frame(banded, whole.frame());
    size_t hits = 0;
    for (int32_t id : banded.id) hits += id >= 0;
    EXPECT_GT(hits, banded.id.size() / 20);
}

}  // namespace
}  // namespace csgray
