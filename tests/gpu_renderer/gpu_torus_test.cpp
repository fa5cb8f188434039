// The GPU tracer's torus (float) against the CPU reference (double, Embree) on a scene of tori:
// a thin tube (0.01), an ordinary ring cut by a box, a horn torus, non-uniformly scaled and
// rotated, seen through the camera and by rays aimed along, through and tangent to the tubes.
// Float costs digits only: the same primitive on >= 99.9% of rays, t within 1e-4 relative.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/camera.h"
#include "core/flatten.h"
#include "cpu_reference/embree_renderer.h"
#include "gpu_test_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

Affine turn(double degrees, int axis) {
    double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
    Affine r;
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    r.m[i][i] = c, r.m[i][j] = -s, r.m[j][i] = s, r.m[j][j] = c;
    return r;
}

Tree torus_scene() {
    Tree t;
    uint32_t thin = t.add_leaf(test::torus_primitive(0.01, Affine::translation({0, 0, 1.2}) * turn(30, 0) * Affine::scaling({1.4, 1.0, 1.0}), 0));
    Primitive cut;
    cut.kind = PrimitiveKind::Box;
    cut.transform = Affine::translation({0, -2, -1}) * Affine::scaling({2, 4, 2});
    cut.input_index = 1;
    uint32_t ring = t.add_leaf(test::torus_primitive(0.3, turn(-20, 1) * Affine::scaling({1.2, 1.2, 0.7}), 2));
    uint32_t cutter = t.add_leaf(cut);
    uint32_t cut_ring = t.add_operation(NodeKind::Difference, {ring, cutter});
    uint32_t horn = t.add_leaf(test::torus_primitive(1.0, Affine::translation({-2.2, 0.5, 0}) * turn(70, 1) * Affine::scaling({0.6, 0.6, 0.9}), 3));
    t.root = t.add_operation(NodeKind::Union, {thin, cut_ring, horn});
    return t;
}

std::vector<Ray> torus_rays(const Tree& tree, const FlatScene& scene) {
    std::vector<Ray> rays;
    const int w = 160, h = 120;
    Camera cam = fit_camera(scene.bounds, w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) rays.push_back(cam.primary_ray(x, y, w, h));
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    for (const Primitive& p : tree.primitives) {
        if (p.kind != PrimitiveKind::Torus) continue;
        const double m = p.torus_minor;
        for (int k = 0; k < 2000; ++k) {
            double phi = 2 * M_PI * u(rng), theta = 2 * M_PI * u(rng);
            Vec3 radial{std::cos(phi), std::sin(phi), 0};
            Vec3 normal = radial * std::cos(theta) + Vec3{0, 0, std::sin(theta)};
            Vec3 o, d;
            if (k % 3 == 0) {  // along the axis through the hole
                o = Vec3{0, 0, -4} + radial * ((1 - m) * u(rng)), d = {0, 0, 1};
            } else if (k % 3 == 1) {  // through the axis
                d = normalize(Vec3{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}), o = Vec3{0, 0, m * (2 * u(rng) - 1)} - d * 4.0;
            } else {  // tangent to the tube, nudged out or in by 1% of it
                Vec3 tangent = normalize(cross(normal, Vec3{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}));
                o = radial + normal * (m * (k % 2 ? 1.01 : 0.99)) - tangent * 4.0, d = tangent;
            }
            rays.push_back({p.transform.point(o), p.transform.vector(d), 0});
        }
    }
    return rays;
}

TEST(GpuRenderer, MatchesCpuOnTori) {
    CSGRAY_SKIP_WITHOUT_GPU();
    Tree tree = torus_scene();
    FlatScene scene = flatten(tree);
    std::vector<Ray> rays = torus_rays(tree, scene);
    EmbreeRenderer cpu(scene);
    std::unique_ptr<GpuRenderer> gpu;
    Status st = GpuRenderer::create(scene, {}, gpu);
    ASSERT_TRUE(st.ok) << st.to_string();
    std::vector<RayHit> expected(rays.size()), got(rays.size());
    TraceStats cpu_stats, gpu_stats;
    EXPECT_TRUE(cpu.trace(rays, expected, cpu_stats).ok);
    EXPECT_TRUE(gpu->trace(rays, got, gpu_stats).ok);
    EXPECT_EQ(gpu_stats.aborted, 0u);
    uint64_t hits = 0, id_differ = 0, both = 0, t_differ = 0;
    double worst = 0;
    std::string first;
    for (size_t i = 0; i < rays.size(); ++i) {
        hits += expected[i].hit();
        bool same = got[i].id == expected[i].id;
        id_differ += !same;
        if (same && got[i].hit()) {
            ++both;
            double scale = std::max({std::fabs(expected[i].t), length(rays[i].origin), 1e-30});
            double rel = std::fabs(got[i].t - expected[i].t) / scale;
            worst = std::max(worst, rel);
            t_differ += rel > 1e-4;
            same = rel <= 1e-4;
        }
        if (!same && first.empty()) first = test::describe(rays[i], got[i], expected[i]) + " (gpu, cpu)";
    }
    std::printf("tori: %zu rays (%llu hit), ids differ on %llu, t differs on %llu of %llu; worst relative t %.2e\n", rays.size(),
                (unsigned long long)hits, (unsigned long long)id_differ, (unsigned long long)t_differ, (unsigned long long)both, worst);
    EXPECT_LE(double(id_differ), 0.001 * double(rays.size())) << first;
    EXPECT_EQ(t_differ, 0u) << first;
    EXPECT_GT(hits, rays.size() / 10);
}

}  // namespace
}  // namespace csgray
