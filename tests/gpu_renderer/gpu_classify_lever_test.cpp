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
#include "gpu_cpu_agreement.h"
#include "gpu_test_support.h"
#include "optimizer/optimize.h"
#include "property/overlap_trees.h"
#include "property/side_by_side.h"
#include "scenes/cheese.h"
#include "test_helpers.h"

namespace csgray {
namespace {

TEST(GpuClassifyLever, MatchesCpuOnHeavyOverlap) {
    CSGRAY_SKIP_WITHOUT_GPU();
    std::vector<Box> bounds;
    FlatScene scene = optimizer::optimize(test::side_by_side(24, test::overlap::overlap_tree, bounds));
    std::vector<Ray> rays = test::side_by_side_rays(
        bounds, [](size_t k, const Box& b) { return test::overlap::rays_for(k * 31 + 5, b, 400); });
    std::vector<RayHit> cpu = test::trace_kernel(scene, rays);
    std::vector<RayHit> gpu = test::gpu_hits(scene, rays);
    test::GpuCpuAgreement count;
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
    std::vector<RayHit> gpu = test::gpu_hits(scene, rays);
    test::GpuCpuAgreement count;
    for (size_t i = 0; i < rays.size(); ++i) count.add(rays[i], gpu[i], cpu[i]);
    count.check("dense cheese", count.rays / 2);
}

}  // namespace
}  // namespace csgray
