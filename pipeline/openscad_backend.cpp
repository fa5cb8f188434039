#include "pipeline/openscad_backend.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/scratch_dir.h"
#include "cpu_reference/mesh_renderer.h"
#include "importers/openscad/openscad_stl_export.h"
#include "pipeline/save_model.h"

namespace csgray::pipeline {

namespace {

// The mesh renderer under the name users asked for.
class OpenScadMeshRenderer : public MeshRenderer {
public:
    using MeshRenderer::MeshRenderer;
    std::string name() const override { return "openscad"; }
};

}  // namespace

Status create_openscad_backend(const Model& model, const BackendOptions& options, std::unique_ptr<Renderer>& out) {
    ScratchDir scratch;
    std::string input = model.path;
    std::string ext = lower_extension(model.path);
    if (ext != ".scad" && ext != ".csg") {
        if (Status st = scratch.create("csgray-openscad-input"); !st.ok) return st;
        input = scratch.file(std::filesystem::path(model.path).stem().string() + ".csg");
        SaveOptions so;
        so.source_name = model.path;
        so.limits = model.limits;
        if (Status st = save_model(input, model.tree, so, nullptr); !st.ok) return st;
    }
    openscad::OpenScadExportOptions eo;
    static_cast<openscad::OpenScadProgram&>(eo) = options.openscad;
    if (!eo.timeout_chosen) eo.timeout_seconds = std::max(eo.timeout_seconds, openscad::kRenderTimeoutSeconds);
    eo.limits = model.limits;
    if (options.progress) std::fprintf(stderr, "csgray: openscad: evaluating %s (CGAL) and exporting STL\n", model.path.c_str());
    TriangleMesh mesh;
    double seconds = 0;
    if (Status st = openscad::openscad_stl_mesh(input, eo, mesh, seconds); !st.ok) return st;
    // One mesh for the whole model: no face knows its leaf (id -1); shaded with the first
    // primitive's colour.
    out = std::make_unique<OpenScadMeshRenderer>(model.scene, std::move(mesh), std::vector<int32_t>{}, options.renderer);
    return Status::success();
}

}  // namespace csgray::pipeline
