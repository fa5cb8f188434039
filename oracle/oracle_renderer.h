// The oracle as a Renderer backend, so frames, comparisons and benchmarks can run it like any
// tracer. Parallel over blocks of rays with TBB; each ray is independent.
#pragma once
#include <span>
#include <string>

#include "core/flat_scene.h"
#include "core/renderer.h"

namespace csgray {

class OracleRenderer : public Renderer {
public:
    // Keeps a reference: the scene must outlive the renderer.
    explicit OracleRenderer(const FlatScene& scene, RendererOptions options = {});
    OracleRenderer(FlatScene&&, RendererOptions = {}) = delete;

    std::string name() const override { return "oracle"; }
    // Adds the rays and the wall time to stats; max_depth and max_iterations stay untouched
    // (the oracle has no stack and no automaton).
    Status trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) override;

private:
    const FlatScene& scene_;
    RendererOptions options_;
};

}  // namespace csgray
