// `--renderer gpu`: the shared single-hit kernel as an OpenGL compute shader, one invocation per
// ray, on a headless EGL context (Mesa llvmpipe here, the NVIDIA driver on a GPU machine). The GLSL
// side computes in float, so t agrees with the CPU reference to ~1e-5 relative, not 1e-12.
// No GL types in this header: the CLI includes it.
#pragma once
#include <memory>
#include <string>

#include "core/flat_scene.h"
#include "core/renderer.h"
#include "core/status.h"
#include "gpu_renderer/stack_size.h"

namespace csgray {

struct GpuRendererOptions {
    uint32_t max_stack = gpu::kMaxGpuStack;  // scenes with a larger stack_bound are refused
};

class GpuRenderer : public Renderer {
public:
    // Fails with a clear message (naming --renderer cpu) when no GL 4.3 context can be made, the
    // tree is too deep for the GPU stack, or an array exceeds the device's buffer limit.
    static Status create(const FlatScene& scene, const RendererOptions& options, std::unique_ptr<GpuRenderer>& out,
                         const GpuRendererOptions& gpu_options = {});
    ~GpuRenderer() override;
    std::string name() const override { return "gpu"; }
    // Calls are serialised (one GL context). If the device fails mid-trace, every ray of the call
    // is returned as a miss and the reason as the status.
    Status trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) override;
    // Rebuilds the top-level BVH over FlatScene::objects on the CPU and uploads it; from then on
    // rays walk the object level instead of node 0.
    Status set_object_transforms(std::span<const Affine> to_world) override;

    std::string device() const override;  // "EGL surfaceless, llvmpipe (...), OpenGL 4.5 ..."
    uint32_t stack_size() const;                    // the compiled CSG_MAX_STACK variant in use

    struct Impl;

private:
    explicit GpuRenderer(const FlatScene& scene);
    const FlatScene& scene_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace csgray
