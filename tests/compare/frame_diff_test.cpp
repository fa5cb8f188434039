// compare/frame_diff and edge_mask on frames whose geometry is known exactly: a disc (or a
// plane) seen by a real Camera, depths and normals computed per pixel from the ray. Each test
// makes one change the comparison must see, or one it must forgive, and checks which it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "compare/edge_mask.h"
#include "compare/frame_diff.h"
#include "compare/tolerance.h"
#include "core/camera.h"

namespace csgray {
namespace {

using compare::DiffOptions;
using compare::PairDiff;

constexpr int kW = 96, kH = 72;

Camera top_camera() {
    Camera c;
    c.eye = {0, 0, 10};
    c.target = {0, 0, 0};
    c.up = {0, 1, 0};
    c.fov_degrees = 40;
    return c;
}

// The plane z = 0 inside the disc |p - center| <= radius, normal `normal`, id 7; a miss elsewhere.
Frame disc_frame(const Camera& cam, Vec3 center, double radius, Vec3 normal = {0, 0, 1}, double depth_offset = 0) {
    Frame f;
    f.resize(kW, kH);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            Ray r = cam.primary_ray(x, y, kW, kH);
            double t = -r.origin.z / r.direction.z;
            Vec3 p = r.origin + r.direction * t;
            if (length(p - center) > radius) continue;
            size_t i = size_t(y) * kW + x;
            f.depth[i] = float(t + depth_offset);
            f.normal[i] = normal;
            f.id[i] = 7;
            f.color[i] = {200, 180, 40};
        }
    return f;
}

// World size of one pixel on the plane z = 0 seen from the top camera.
double pixel_size(const Camera& cam) { return 2 * 10 * std::tan(cam.fov_degrees * M_PI / 360) / kH; }

DiffOptions options(const Camera& cam) {
    DiffOptions o;
    o.camera = cam;
    o.diagonal = 10;
    o.compare_ids = true;
    return o;
}

compare::PairTolerance exact() { return compare::tolerance_for({"cpu"}, {"oracle"}); }

TEST(FrameDiff, IdenticalFramesAgreeExactly) {
    Camera cam = top_camera();
    Frame a = disc_frame(cam, {}, 2.5);
    PairDiff d = compare::diff_frames(a, a, options(cam), exact());
    EXPECT_TRUE(d.within_tolerance());
    EXPECT_GT(d.both_hit_judged, 1000u);
    EXPECT_EQ(d.hit_mismatch_judged + d.hit_mismatch_edge, 0u);
    EXPECT_EQ(d.depth.max, 0);
    EXPECT_EQ(d.normal.max, 0);
    EXPECT_EQ(d.ids_agree, d.ids_compared);
}

TEST(FrameDiff, SubPixelSilhouetteShiftIsForgiven) {
    Camera cam = top_camera();
    Frame a = disc_frame(cam, {}, 2.5);
    Frame b = disc_frame(cam, {}, 2.5 + 0.6 * pixel_size(cam));
    PairDiff d = compare::diff_frames(a, b, options(cam), exact());
    EXPECT_GT(d.hit_mismatch_edge, 0u) << "the shift must change some pixels, or this test tests nothing";
    EXPECT_EQ(d.hit_mismatch_judged, 0u);
    EXPECT_TRUE(d.within_tolerance()) << d.violations.front();
}

TEST(FrameDiff, ShiftOfSeveralPixelsIsJudged) {
    Camera cam = top_camera();
    Frame a = disc_frame(cam, {}, 2.5);
    Frame b = disc_frame(cam, {3 * pixel_size(cam), 0, 0}, 2.5);
    PairDiff d = compare::diff_frames(a, b, options(cam), exact());
    EXPECT_GT(d.hit_mismatch_judged, 20u);
    EXPECT_FALSE(d.within_tolerance());
}

TEST(FrameDiff, GapInOneFrameOnlyIsJudged) {
    Camera cam = top_camera();
    Frame a = disc_frame(cam, {}, 2.5);
    Frame b = a;
    // A 2x2 hole in the middle of B: an edge in B, none in A, so nothing of it is excused.
    for (int y : {35, 36})
        for (int x : {47, 48}) {
            size_t i = size_t(y) * kW + x;
            b.depth[i] = INFINITY;
            b.normal[i] = {};
            b.id[i] = -1;
        }
    PairDiff d = compare::diff_frames(a, b, options(cam), exact());
    EXPECT_EQ(d.hit_mismatch_judged, 4u);
    EXPECT_FALSE(d.within_tolerance());
}

TEST(FrameDiff, DepthAndNormalErrorsAreMeasuredRelativeToTheDiagonal) {
    Camera cam = top_camera();
    Frame a = disc_frame(cam, {}, 2.5);
    double tilt = 5 * M_PI / 180;
    Frame b = disc_frame(cam, {}, 2.5, {std::sin(tilt), 0, std::cos(tilt)}, 0.01);
    PairDiff d = compare::diff_frames(a, b, options(cam), exact());
    EXPECT_NEAR(d.depth.median, 0.001, 1e-6);  // 0.01 over a diagonal of 10
    EXPECT_NEAR(d.depth.max, 0.001, 1e-6);
    EXPECT_NEAR(d.normal.median, 5, 1e-3);
    EXPECT_EQ(d.depth_outliers, d.both_hit_judged);
    EXPECT_EQ(d.violations.size(), 2u);
}

TEST(FrameDiff, DifferentIdsAreCoincidentOnlyWhereTheCallbackSaysSo) {
    Camera cam = top_camera();
    Frame a = disc_frame(cam, {}, 2.5);
    Frame b = a;
    for (size_t i = 0; i < b.id.size(); ++i)
        if (b.id[i] >= 0 && int(i % kW) < kW / 2) b.id[i] = 9;
    DiffOptions o = options(cam);
    o.coincident = [](int px, int py, int32_t ia, int32_t ib, double) { return ia == 7 && ib == 9 && px < kW * 3 / 8 && py >= 0; };
    PairDiff d = compare::diff_frames(a, b, o, exact());
    EXPECT_GT(d.ids_coincident, 100u);
    EXPECT_GT(d.ids_wrong, 100u);
    EXPECT_EQ(d.ids_agree + d.ids_coincident + d.ids_wrong, d.ids_compared);
    EXPECT_FALSE(d.within_tolerance());
}

TEST(EdgeMask, GrazingPlaneIsOneSurfaceAndItsOutlineIsAnEdge) {
    // The plane z = 0 seen from 5 degrees above: its depth jumps by many times the pixel size
    // from row to row, yet it is one surface.
    Camera cam;
    cam.eye = {0, -20, 20 * std::tan(5 * M_PI / 180)};
    cam.target = {0, 0, 0};
    cam.up = {0, 0, 1};
    cam.fov_degrees = 30;
    Frame f = disc_frame(cam, {}, 8);
    std::vector<uint8_t> e = compare::edge_pixels(f, cam);
    size_t hits = 0, edges = 0, interior_edges = 0;
    for (int y = 1; y + 1 < kH; ++y)
        for (int x = 1; x + 1 < kW; ++x) {
            size_t i = size_t(y) * kW + x;
            bool all_hit = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) all_hit &= std::isfinite(f.depth[i + dy * kW + dx]);
            hits += std::isfinite(f.depth[i]);
            edges += e[i];
            interior_edges += all_hit && e[i];
        }
    EXPECT_GT(hits, 200u);
    EXPECT_GT(edges, 20u);
    EXPECT_EQ(interior_edges, 0u);
}

TEST(Summarize, NearestRankQuantiles) {
    std::mt19937_64 rng(12345);
    for (int n : {1, 2, 3, 99, 100, 101, 1000}) {
        std::vector<double> v(static_cast<size_t>(n));
        for (double& x : v) x = std::uniform_real_distribution<double>(0, 1)(rng);
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        compare::Distribution d = compare::summarize(v);
        EXPECT_EQ(d.count, size_t(n));
        EXPECT_EQ(d.median, sorted[size_t(std::ceil(0.5 * n)) - 1]) << n;
        EXPECT_EQ(d.p99, sorted[size_t(std::ceil(0.99 * n)) - 1]) << n;
        EXPECT_EQ(d.max, sorted.back());
    }
}

TEST(Tolerance, ClassesFollowWhatTheRenderersCompute) {
    compare::RendererTraits cpu{"cpu"}, gpu{"gpu"}, openscad{"openscad"};
    gpu.float_precision = true;
    openscad.leaf_ids = false;
    EXPECT_EQ(compare::tolerance_for(cpu, gpu).name, "float");
    compare::PairTolerance faceted = compare::tolerance_for(cpu, openscad);
    EXPECT_EQ(faceted.name, "exact");
    EXPECT_LT(faceted.max_wrong_ids, 0) << "openscad's one mesh has no leaf ids";
    openscad.tessellated = true;  // --fidelity smooth
    compare::PairTolerance smooth = compare::tolerance_for(cpu, openscad);
    EXPECT_EQ(smooth.name, "tessellated");
    EXPECT_LT(smooth.normal_limit_degrees, 0);
    EXPECT_GT(smooth.depth_limit, faceted.depth_limit);
}

}  // namespace
}  // namespace csgray
