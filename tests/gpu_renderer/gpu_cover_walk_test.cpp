// The GPU (float, llvmpipe in CI) against the CPU kernel (double, the covered-stretch walk on) on
// the chain trees of tests/property/chain_trees.h: chains of differences cutting unions of heavy
// overlap, flush cutters, tori, unions of groups, as written and optimized. The GLSL build has the
// walk off for now (CSG_COVER_WALK, glsl_prelude.glsl: with it on, 28 of the as-written scene's
// 9,000 rays differ from the CPU; each tree alone and the optimized scene agree), so today this
// shows the GPU's per-node lever and the CPU's walk give the same surfaces; it is the test to run
// when the walk is turned on in GLSL. Per ray, gpu_vs_cpu_test.cpp's bars: the same primitive on
// >= 99.9% of rays, t within 1e-4 relative where both hit the same one.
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
#include "property/chain_trees.h"
#include "property/side_by_side.h"
#include "test_helpers.h"

namespace csgray {
namespace {

void check_chains(bool optimized) {
    std::vector<Box> bounds;
    Tree tree = test::chain::side_by_side(20, bounds);
    FlatScene scene = optimized ? optimizer::optimize(tree) : flatten(tree);
    std::vector<Ray> rays = test::side_by_side_rays(
        bounds, [](size_t k, const Box& b) { return test::overlap::rays_for(k * 37 + 3, b, 300); });
    std::vector<RayHit> cpu = test::trace_kernel(scene, rays);
    std::vector<RayHit> gpu = test::gpu_hits(scene, rays);
    test::GpuCpuAgreement count;
    for (size_t i = 0; i < rays.size(); ++i) count.add(rays[i], gpu[i], cpu[i]);
    count.check(optimized ? "chains, optimized" : "chains, as written", count.rays / 5);
}

TEST(GpuCoverWalk, MatchesCpuOnChainsAsWritten) {
    CSGRAY_SKIP_WITHOUT_GPU();
    check_chains(false);
}

TEST(GpuCoverWalk, MatchesCpuOnOptimizedChains) {
    CSGRAY_SKIP_WITHOUT_GPU();
    check_chains(true);
}

}  // namespace
}  // namespace csgray
