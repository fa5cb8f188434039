// Moving objects on the GPU: the object level uploaded by set_object_transforms gives the same
// first hits as the CPU reference after the same motion.
#include <gtest/gtest.h>

#include "cpu_reference/embree_renderer.h"
#include "gpu_test_support.h"
#include "optimizer/optimize.h"
#include "test_helpers.h"

namespace csgray {
namespace {

TEST(GpuMovingObjects, MatchesTheCpuAfterTheObjectsMove) {
    CSGRAY_SKIP_WITHOUT_GPU();
    uint64_t total = 0, same_id = 0, both = 0, t_ok = 0;
    for (uint64_t seed = 1; seed <= 30; ++seed) {
        std::vector<std::vector<uint32_t>> primitives_of;
        Tree tree = test::several_objects(4, seed, primitives_of);
        FlatScene scene = optimizer::optimize(tree, nullptr, {true});
        std::vector<Affine> motion(4);
        for (size_t k = 0; k < 4; ++k) {
            double a = 0.5 * double(k + seed);
            Affine rot;
            rot.m = {{{std::cos(a), 0, std::sin(a), 0}, {0, 1, 0, 0}, {-std::sin(a), 0, std::cos(a), 0}}};
            Vec3 c{8.0 * double(k), 0, 0};
            motion[k] = Affine::translation(c + Vec3{0, 0.4, 0}) * rot * Affine::translation(-c);
        }
        EmbreeRenderer cpu(scene);
        ASSERT_TRUE(cpu.set_object_transforms(motion).ok);
        std::unique_ptr<GpuRenderer> gpu;
        ASSERT_TRUE(GpuRenderer::create(scene, {}, gpu).ok);
        ASSERT_TRUE(gpu->set_object_transforms(motion).ok);
        Box world = scene.bounds;
        world.expand(world.min - Vec3{1, 1, 1});
        world.expand(world.max + Vec3{1, 1, 1});
        auto rays = test::random_rays(seed + 300, world, 300);
        std::vector<RayHit> c(rays.size()), g(rays.size());
        TraceStats st;
        EXPECT_TRUE(cpu.trace(rays, c, st).ok);
        EXPECT_TRUE(gpu->trace(rays, g, st).ok);
        for (size_t i = 0; i < rays.size(); ++i) {
            ++total;
            same_id += c[i].id == g[i].id;
            if (c[i].hit() && g[i].hit()) {
                ++both;
                t_ok += std::fabs(c[i].t - g[i].t) <= 1e-4 * std::max(1.0, c[i].t);
            }
        }
    }
    std::printf("%llu rays: same id %llu, both hit %llu, t within 1e-4 %llu\n", (unsigned long long)total,
                (unsigned long long)same_id, (unsigned long long)both, (unsigned long long)t_ok);
    // The GPU-vs-CPU bar: the same primitive on 99.9% of rays, t within 1e-4 where both hit.
    EXPECT_GE(double(same_id), 0.999 * double(total));
    EXPECT_GE(double(t_ok), 0.999 * double(both));
    EXPECT_GT(both, total / 50);  // four small objects spread along x: most random rays miss
}

}  // namespace
}  // namespace csgray
