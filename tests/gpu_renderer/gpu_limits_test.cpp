// What the GPU tracer refuses and how it reports: a tree deeper than its fixed stack is refused
// with an error (never a wrong picture), the iteration bound stops rays and is counted, and
// TraceStats is filled like the CPU backend's.
#include <gtest/gtest.h>

#include "pipeline/backends.h"
#include "core/camera.h"
#include "core/flatten.h"
#include "gpu_test_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// A difference of `n` overlapping spheres: binarised left-deep, its height is n - 1.
Tree deep_difference(int n) {
    Tree tree;
    std::vector<uint32_t> children;
    for (int i = 0; i < n; ++i) {
        Primitive p;
        p.kind = PrimitiveKind::Sphere;
        p.transform = Affine::translation({0.001 * i, 0, 0});  // all overlap the first: none is dropped
        p.input_index = uint32_t(i);
        children.push_back(tree.add_leaf(p));
    }
    tree.root = tree.add_operation(NodeKind::Difference, children);
    return tree;
}

TEST(GpuStack, VariantsArePowersOfTwoFromEight) {
    EXPECT_EQ(gpu::stack_variant(0), 8u);
    EXPECT_EQ(gpu::stack_variant(8), 8u);
    EXPECT_EQ(gpu::stack_variant(9), 16u);
    EXPECT_EQ(gpu::stack_variant(200), 256u);
    EXPECT_EQ(gpu::stack_variant(256), 256u);
}

TEST(GpuStack, TreeDeeperThanTheGpuStackIsRefused) {
    FlatScene scene = flatten(deep_difference(300));
    ASSERT_GT(scene.stack_bound, gpu::kMaxGpuStack);
    std::unique_ptr<GpuRenderer> gpu;
    Status st = GpuRenderer::create(scene, {}, gpu);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(gpu, nullptr);
    EXPECT_NE(st.message.find("--renderer cpu"), std::string::npos) << st.message;
    EXPECT_NE(st.message.find("optimized"), std::string::npos) << st.message;
    // Through the backend registry too, which is what render and bench call.
    pipeline::Model model;
    pipeline::LoadOptions unoptimized;
    unoptimized.optimize = false;
    ASSERT_TRUE(pipeline::model_from_tree(deep_difference(300), "deep", unoptimized, model).ok);
    std::unique_ptr<Renderer> any;
    EXPECT_FALSE(pipeline::create_backend("gpu", model, {}, any).ok);
    EXPECT_EQ(any, nullptr);
}

TEST(GpuStack, ALowerLimitRefusesWhatItCannotHold) {
    FlatScene scene = flatten(deep_difference(12));  // height 11
    std::unique_ptr<GpuRenderer> gpu;
    EXPECT_FALSE(GpuRenderer::create(scene, {}, gpu, {.max_stack = 8}).ok);
    CSGRAY_SKIP_WITHOUT_GPU();
    ASSERT_TRUE(GpuRenderer::create(scene, {}, gpu, {.max_stack = 16}).ok);
    EXPECT_EQ(gpu->stack_size(), 16u);
}

std::vector<Ray> view_rays(const FlatScene& scene, int w, int h) {
    Camera cam = fit_camera(scene.bounds, w, h);
    std::vector<Ray> rays;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) rays.push_back(cam.primary_ray(x, y, w, h));
    return rays;
}

TEST(GpuRenderer, FillsTraceStats) {
    CSGRAY_SKIP_WITHOUT_GPU();
    FlatScene scene = flatten(deep_difference(12));
    std::vector<Ray> rays = view_rays(scene, 40, 30);
    std::unique_ptr<GpuRenderer> gpu;
    ASSERT_TRUE(GpuRenderer::create(scene, {}, gpu).ok);
    std::vector<RayHit> hits(rays.size());
    TraceStats stats;
    EXPECT_TRUE(gpu->trace(rays, hits, stats).ok);
    EXPECT_EQ(stats.rays, rays.size());
    EXPECT_EQ(stats.aborted, 0u);
    EXPECT_EQ(stats.max_depth, scene.stack_bound);  // the center rays go all the way down
    EXPECT_GT(stats.max_iterations, stats.max_depth);
    EXPECT_GT(stats.seconds, 0.0);
}

TEST(GpuRenderer, IterationBoundStopsRaysAndCountsThem) {
    CSGRAY_SKIP_WITHOUT_GPU();
    FlatScene scene = flatten(deep_difference(12));
    std::vector<Ray> rays = view_rays(scene, 40, 30);
    RendererOptions options;
    options.max_iterations = 3;  // fewer steps than the tree is deep
    std::unique_ptr<GpuRenderer> gpu;
    ASSERT_TRUE(GpuRenderer::create(scene, options, gpu).ok);
    std::vector<RayHit> hits(rays.size());
    TraceStats stats;
    EXPECT_TRUE(gpu->trace(rays, hits, stats).ok);
    EXPECT_GT(stats.aborted, 0u);
    for (const RayHit& h : hits) EXPECT_FALSE(h.hit());  // an aborted ray is a miss, never a guess
}

TEST(GpuRenderer, EmptySceneGivesMisses) {
    CSGRAY_SKIP_WITHOUT_GPU();
    FlatScene empty;
    std::unique_ptr<GpuRenderer> gpu;
    ASSERT_TRUE(GpuRenderer::create(empty, {}, gpu).ok);
    std::vector<Ray> rays(10);
    std::vector<RayHit> hits(rays.size());
    TraceStats stats;
    EXPECT_TRUE(gpu->trace(rays, hits, stats).ok);
    EXPECT_EQ(stats.rays, 10u);
    for (const RayHit& h : hits) EXPECT_FALSE(h.hit());
}

}  // namespace
}  // namespace csgray
