// The classification lever in GLSL (float, llvmpipe in CI) against the CPU kernel (double, the
// lever on): the GPU shader always classifies where docs/traversal.md says it may, so agreement
// on heavy-overlap trees and on the dense cheese shows the GLSL walk (csg_membership.glsl.h)
// answers as the C++ one does. Per ray, the same bars as gpu_vs_cpu_test.cpp: the same primitive
// on >= 99.9% of rays, t within 1e-4 relative where both hit the same one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/camera.h"
#include "core/flatten.h"
#include "core/kernel.h"
#include "gpu_test_support.h"
#include "optimizer/optimize.h"
#include "property/overlap_trees.h"
#include "scenes/cheese.h"
#include "test_helpers.h"

namespace csgray {
namespace {

struct Count {
    uint64_t rays = 0, hits = 0, id_mismatches = 0, t_mismatches = 0, same_t_other_id = 0;
    std::string first;
    void add(const Ray& ray, const RayHit& gpu, const RayHit& cpu) {
        ++rays;
        hits += cpu.hit();
        bool ok = gpu.id == cpu.id;
        // A different primitive at the same t: coincident faces (flush boxes in a union share a
        // plane), where either id is right; t must still agree.
        if (!ok && gpu.hit() && cpu.hit() &&
            std::fabs(gpu.t - cpu.t) <= 1e-4 * std::max({std::fabs(cpu.t), length(ray.origin), 1e-30}))
            ok = true, ++same_t_other_id;
        id_mismatches += !ok;
        if (ok && gpu.hit() && cpu.hit()) {
            double scale = std::max({std::fabs(cpu.t), length(ray.origin), 1e-30});
            bool t_ok = std::fabs(gpu.t - cpu.t) <= 1e-4 * scale;
            t_mismatches += !t_ok;
            ok = t_ok;
        }
        if (!ok && first.empty()) first = test::describe(ray, gpu, cpu) + " (gpu, cpu)";
    }
    void check(const char* what, uint64_t min_hits) const {
        std::printf("%s: %llu rays (%llu hit), %llu ids differ (and %llu at the same t), %llu t differ\n", what,
                    (unsigned long long)rays, (unsigned long long)hits, (unsigned long long)id_mismatches,
                    (unsigned long long)same_t_other_id, (unsigned long long)t_mismatches);
        EXPECT_GE(1.0 - double(id_mismatches) / double(rays), 0.999) << first;
        EXPECT_EQ(t_mismatches, 0u) << first;
        EXPECT_GT(hits, min_hits);
    }
};

std::vector<RayHit> gpu_hits(const FlatScene& scene, const std::vector<Ray>& rays) {
    std::unique_ptr<GpuRenderer> gpu;
    Status st = GpuRenderer::create(scene, {}, gpu);
    EXPECT_TRUE(st.ok) << st.to_string();
    std::vector<RayHit> hits(rays.size());
    if (!gpu) return hits;
    TraceStats stats;
    EXPECT_TRUE(gpu->trace(rays, hits, stats).ok);
    EXPECT_EQ(stats.aborted, 0u);
    return hits;
}

// Several overlap trees side by side (12 units apart; each fits in [-2, 6]^3) in one scene: one shader build for all.
Tree side_by_side(int count, std::vector<Box>& bounds) {
    Tree all;
    std::vector<uint32_t> roots;
    for (int k = 0; k < count; ++k) {
        Tree t = test::overlap::overlap_tree(uint64_t(k + 1));
        const uint32_t node_base = uint32_t(all.nodes.size()), prim_base = uint32_t(all.primitives.size());
        const Affine shift = Affine::translation({12.0 * k, 0, 0});
        for (Primitive p : t.primitives) {
            p.transform = shift * p.transform;
            p.input_index += prim_base;
            all.primitives.push_back(p);
        }
        for (TreeNode n : t.nodes) {
            if (n.kind == NodeKind::Leaf) n.primitive += prim_base;
            for (uint32_t& c : n.children) c += node_base;
            all.nodes.push_back(n);
        }
        roots.push_back(t.root + node_base);
        bounds.push_back(flatten(t).bounds);  // unshifted: rays are made for it, then shifted
    }
    all.root = all.add_operation(NodeKind::Union, roots);
    return all;
}

TEST(GpuClassifyLever, MatchesCpuOnHeavyOverlap) {
    CSGRAY_SKIP_WITHOUT_GPU();
    std::vector<Box> bounds;
    FlatScene scene = optimizer::optimize(side_by_side(24, bounds));
    std::vector<Ray> rays;
    for (size_t k = 0; k < bounds.size(); ++k) {
        std::vector<Ray> some = test::overlap::rays_for(k * 31 + 5, bounds[k], 400);
        for (Ray& r : some) r.origin = r.origin + Vec3{12.0 * double(k), 0, 0};
        rays.insert(rays.end(), some.begin(), some.end());
    }
    std::vector<RayHit> cpu = test::trace_kernel(scene, rays);
    std::vector<RayHit> gpu = gpu_hits(scene, rays);
    Count count;
    for (size_t i = 0; i < rays.size(); ++i) count.add(rays[i], gpu[i], cpu[i]);
    count.check("heavy overlap", count.rays / 5);
}

TEST(GpuClassifyLever, MatchesCpuOnTheDenseCheese) {
    CSGRAY_SKIP_WITHOUT_GPU();
    FlatScene scene = optimizer::optimize(scenes::generate_cheese(scenes::dense_cheese_params(), 1, "cheese-dense"));
    constexpr int kWidth = 96, kHeight = 54;
    Camera cam;  // above the top face, filling the frame (bench/README's dense cheese view)
    cam.eye = {40, 10, 95};
    cam.target = {40, 25, 18};
    std::vector<Ray> rays;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) rays.push_back(cam.primary_ray(x, y, kWidth, kHeight));
    std::vector<RayHit> cpu = test::trace_kernel(scene, rays);
    std::vector<RayHit> gpu = gpu_hits(scene, rays);
    Count count;
    for (size_t i = 0; i < rays.size(); ++i) count.add(rays[i], gpu[i], cpu[i]);
    count.check("dense cheese", count.rays / 2);
}

}  // namespace
}  // namespace csgray
