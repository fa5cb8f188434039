// The CPU reference tracer: the shared single-hit kernel (core/kernel.h) behind Embree 3 user
// geometry, so Embree's BVH culls whole CSG objects and TBB runs tiles in parallel.
#pragma once
#include <memory>
#include <vector>

#include "core/flat_scene.h"
#include "core/renderer.h"

namespace csgray {

class EmbreeRenderer : public Renderer {
public:
    // Keeps a reference: the scene must outlive the renderer (so a temporary is refused).
    explicit EmbreeRenderer(const FlatScene& scene, RendererOptions options = {});
    EmbreeRenderer(FlatScene&&, RendererOptions = {}) = delete;
    ~EmbreeRenderer() override;
    std::string name() const override { return "cpu"; }
    Status trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) override;
    // Per object of FlatScene::objects; rebuilds Embree's BVH over the objects (the top level).
    Status set_object_transforms(std::span<const Affine> to_world) override;

    // The CSG subtrees registered as separate Embree primitives for rays starting outside the
    // root box: the scene's objects if it has any, else the operands of the root's union chain.
    const std::vector<uint32_t>& outside_roots() const { return outside_roots_; }

    // Where each Embree primitive of the outside scene sits (object -> world and back).
    struct Placement {
        Affine to_world, to_object;
        bool identity = true;
    };

    struct Impl;

private:
    const FlatScene& scene_;
    RendererOptions options_;
    std::vector<uint32_t> whole_root_{0};
    std::vector<uint32_t> outside_roots_;
    std::vector<uint32_t> object_of_root_;  // per outside root: index into scene.objects, or kNoIndex
    std::vector<Placement> placements_;     // per outside root
    bool moving_ = false;                   // some object is not where it was loaded
    std::unique_ptr<Impl> impl_;
};

}  // namespace csgray
