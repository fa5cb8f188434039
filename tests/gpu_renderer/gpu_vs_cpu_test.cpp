// The GPU tracer (float, OpenGL compute) against the CPU reference (double, Embree) on the same
// flat scenes: random trees from test_helpers and the bundled OpenSCAD examples, per ray. The
// GPU computes in float, so agreement is statistical: the same primitive id on >= 99.9% of rays
// and t within 1e-4 relative on every ray where both hit the same primitive (ids may differ on
// coincident faces, where two primitives own the same surface).
#include <gtest/gtest.h>

#include <algorithm>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "pipeline/model.h"
#include "core/camera.h"
#include "core/flatten.h"
#include "cpu_reference/embree_renderer.h"
#include "gpu_test_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

constexpr double kRequiredIdAgreement = 0.999;
constexpr double kRelativeT = 1e-4;

struct Agreement {
    uint64_t rays = 0, hits = 0, id_mismatches = 0, both_hit = 0, t_mismatches = 0;
    uint64_t same_t_other_id = 0;  // id mismatches at the same t: coincident faces, either id is right
    double worst_t = 0;  // largest relative t difference where both hit the same primitive
    std::string first_failure;

    void add(const Ray& ray, const RayHit& gpu, const RayHit& cpu, const std::string& where) {
        ++rays;
        hits += cpu.hit();
        bool same_id = gpu.id == cpu.id;
        id_mismatches += !same_id;
        bool t_ok = true;
        // t is compared on the same surface; a different primitive (an edge or a coincident face
        // seen differently in float) is the id budget's business.
        if (gpu.hit() && cpu.hit() && same_id) {
            ++both_hit;
            // Relative to the ray's own distance scale: its t, or its origin's distance from the
            // world origin when that is larger (float holds positions to ~6e-8 relative, so a ray
            // starting at |o| = 1 near a surface has absolute errors of ~1e-7 whatever its t).
            double scale = std::max({std::fabs(cpu.t), length(ray.origin), 1e-30});
            double rel = std::fabs(gpu.t - cpu.t) / scale;
            t_ok = rel <= kRelativeT;
            t_mismatches += !t_ok;
            if (same_id) worst_t = std::max(worst_t, rel);
        }
        if (gpu.hit() && cpu.hit() && !same_id)
            same_t_other_id += std::fabs(gpu.t - cpu.t) <= kRelativeT * std::max({std::fabs(cpu.t), length(ray.origin), 1e-30});
        if ((!same_id || !t_ok) && first_failure.empty())
            first_failure = where + ": " + test::describe(ray, gpu, cpu) + " (gpu, cpu)";
    }
    double id_agreement() const { return rays ? 1.0 - double(id_mismatches) / double(rays) : 1.0; }
    double t_agreement() const { return both_hit ? 1.0 - double(t_mismatches) / double(both_hit) : 1.0; }
    void print(const char* what) const {
        std::printf("%s: %llu rays (%llu hit), ids agree on %.4f%% (%llu differ, %llu of them at the same t), t within %.0e on %.4f%% of %llu "
                    "both-hit rays; worst same-primitive relative t %.2e\n",
                    what, (unsigned long long)rays, (unsigned long long)hits, 100 * id_agreement(),
                    (unsigned long long)id_mismatches, (unsigned long long)same_t_other_id, kRelativeT, 100 * t_agreement(), (unsigned long long)both_hit,
                    worst_t);
        if (!first_failure.empty()) std::printf("  first difference: %s\n", first_failure.c_str());
    }
    // min_hits guards against comparing two empty pictures.
    void expect_agreement(uint64_t min_hits) const {
        EXPECT_GE(id_agreement(), kRequiredIdAgreement) << first_failure;
        EXPECT_EQ(t_mismatches, 0u) << first_failure;  // every both-hit ray, not 99.9% of them
        EXPECT_GT(hits, min_hits);
    }
};

std::vector<RayHit> trace(Renderer& r, const std::vector<Ray>& rays, TraceStats& stats) {
    std::vector<RayHit> hits(rays.size());
    EXPECT_TRUE(r.trace(rays, hits, stats).ok);
    return hits;
}

TEST(GpuRenderer, MatchesCpuOnRandomTrees) {
    CSGRAY_SKIP_WITHOUT_GPU();
    constexpr int kTrees = 400, kRaysPerTree = 250;
    Agreement agreement;
    uint64_t aborted = 0;
    for (uint64_t seed = 1; seed <= kTrees; ++seed) {
        FlatScene scene = flatten(test::random_tree(seed));
        std::vector<Ray> rays = test::random_rays(seed * 104729 + 3, scene.bounds, kRaysPerTree);
        EmbreeRenderer cpu(scene);
        std::unique_ptr<GpuRenderer> gpu;
        Status st = GpuRenderer::create(scene, {}, gpu);
        ASSERT_TRUE(st.ok) << "seed " << seed << ": " << st.to_string();
        TraceStats cpu_stats, gpu_stats;
        std::vector<RayHit> expected = trace(cpu, rays, cpu_stats);
        std::vector<RayHit> got = trace(*gpu, rays, gpu_stats);
        aborted += gpu_stats.aborted;
        EXPECT_EQ(gpu_stats.rays, rays.size());
        // The GPU traces the whole tree; Embree the root union's operands: depths differ, but
        // neither may exceed the scene's bound.
        EXPECT_LE(gpu_stats.max_depth, scene.stack_bound) << "seed " << seed;
        for (size_t i = 0; i < rays.size(); ++i)
            agreement.add(rays[i], got[i], expected[i], "tree seed " + std::to_string(seed));
    }
    agreement.print("random trees");
    agreement.expect_agreement(agreement.rays / 10);
    EXPECT_EQ(aborted, 0u);
}

std::vector<std::string> bundled_examples() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(test::source_path("examples/openscad")))
        if (e.path().extension() == ".csg") names.push_back(e.path().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(GpuRenderer, MatchesCpuPerPixelOnBundledExamples) {
    CSGRAY_SKIP_WITHOUT_GPU();
    constexpr int kWidth = 200, kHeight = 150;
    Agreement total;
    for (const std::string& path : bundled_examples()) {
        pipeline::Model model;  // optimized, as `csgray render` loads it
        ASSERT_TRUE(pipeline::load(path, {}, model).ok) << path;
        Camera cam = fit_camera(model.scene.bounds, kWidth, kHeight);
        std::vector<Ray> rays;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) rays.push_back(cam.primary_ray(x, y, kWidth, kHeight));
        EmbreeRenderer cpu(model.scene);
        std::unique_ptr<GpuRenderer> gpu;
        Status st = GpuRenderer::create(model.scene, {}, gpu);
        ASSERT_TRUE(st.ok) << path << ": " << st.to_string();
        TraceStats cpu_stats, gpu_stats;
        std::vector<RayHit> expected = trace(cpu, rays, cpu_stats);
        std::vector<RayHit> got = trace(*gpu, rays, gpu_stats);
        EXPECT_EQ(gpu_stats.aborted, 0u) << path;
        Agreement one;
        std::string name = std::filesystem::path(path).filename().string();
        for (size_t i = 0; i < rays.size(); ++i) {
            std::string where = name + " pixel " + std::to_string(i % kWidth) + "," + std::to_string(i / kWidth);
            one.add(rays[i], got[i], expected[i], where);
            total.add(rays[i], got[i], expected[i], where);
        }
        one.print(name.c_str());
        // Per model a looser bar: a model's coincident faces concentrate its float flips.
        EXPECT_GE(one.id_agreement(), 0.99) << one.first_failure;
    }
    total.print("all bundled examples");
    total.expect_agreement(total.rays / 20);  // the fitted view leaves most pixels background
}

}  // namespace
}  // namespace csgray
