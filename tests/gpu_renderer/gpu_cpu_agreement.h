// The GPU (float) against the CPU kernel (double) ray by ray, with gpu_vs_cpu_test.cpp's bars:
// the same primitive on >= 99.9% of rays (or another at the same t: coincident faces, where
// either id is right), t within 1e-4 relative where both hit.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "gpu_renderer/gpu_renderer.h"
#include "test_helpers.h"

namespace csgray::test {

struct GpuCpuAgreement {
    uint64_t rays = 0, hits = 0, id_mismatches = 0, t_mismatches = 0, same_t_other_id = 0;
    std::string first;
    void add(const Ray& ray, const RayHit& gpu, const RayHit& cpu) {
        ++rays;
        hits += cpu.hit();
        const double scale = std::max({std::fabs(cpu.t), length(ray.origin), 1e-30});
        bool ok = gpu.id == cpu.id;
        if (!ok && gpu.hit() && cpu.hit() && std::fabs(gpu.t - cpu.t) <= 1e-4 * scale) ok = true, ++same_t_other_id;
        id_mismatches += !ok;
        if (ok && gpu.hit() && cpu.hit()) {
            const bool t_ok = std::fabs(gpu.t - cpu.t) <= 1e-4 * scale;
            t_mismatches += !t_ok;
            ok = t_ok;
        }
        if (!ok && first.empty()) first = describe(ray, gpu, cpu) + " (gpu, cpu)";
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

// The GPU renderer's hits (batch interface); none aborted.
inline std::vector<RayHit> gpu_hits(const FlatScene& scene, const std::vector<Ray>& rays) {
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

}  // namespace csgray::test
