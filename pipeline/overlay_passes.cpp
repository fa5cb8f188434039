#include "pipeline/overlay_passes.h"

namespace csgray::pipeline {

Status create_overlay_renderers(const Backend& backend, const Model& model, const BackendOptions& options,
                                OverlayRenderers& out) {
    out = OverlayRenderers{};
    const Backend* use = backend.traits.mesh || backend.traits.runs_openscad ? find_backend("cpu") : &backend;
    if (!use) return Status::error({model.path}, "no cpu backend to trace the preview's overlays");
    for (const Overlay& o : model.overlays) {
        if (!o.model || o.model->scene.empty()) continue;
        std::unique_ptr<Renderer> r;
        if (Status st = use->create(*o.model, options, r); !st.ok) return st;
        out.passes.push_back({r.get(), &traced_scene(*use, *o.model)});
        out.renderers.push_back(std::move(r));
    }
    return Status::success();
}

}  // namespace csgray::pipeline
