// Renderers for a model's preview overlays (`#`, `%`: Model::overlays), for
// FrameRenderer::render's compositing (core/translucent_layers.h).
#pragma once
#include <memory>
#include <vector>

#include "core/translucent_layers.h"
#include "pipeline/backends.h"

namespace csgray::pipeline {

struct OverlayRenderers {
    std::vector<std::unique_ptr<Renderer>> renderers;
    std::vector<OverlayPass> passes;  // one per non-empty overlay, pointing into renderers and the model
};

// Each overlay is traced by `backend` when it traces the CSG tree itself (cpu, gpu, oracle), else
// by cpu: a mesh backend's CGAL or openscad run would judge a preview aid. The model must outlive `out`.
Status create_overlay_renderers(const Backend& backend, const Model& model, const BackendOptions& options,
                                OverlayRenderers& out);

}  // namespace csgray::pipeline
