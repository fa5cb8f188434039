#include "pipeline/backends.h"

#include "cpu_reference/embree_renderer.h"
#include "cpu_reference/mesh_renderer.h"
#include "ground_truth/ground_truth.h"
#include "gpu_renderer/gpu_renderer.h"
#include "oracle/oracle_renderer.h"
#include "pipeline/names.h"
#include "pipeline/openscad_backend.h"

namespace csgray::pipeline {

namespace {

Status create_cpu(const Model& model, const BackendOptions& o, std::unique_ptr<Renderer>& out) {
    out = std::make_unique<EmbreeRenderer>(model.scene, o.renderer);
    return Status::success();
}

Status create_oracle(const Model& model, const BackendOptions& o, std::unique_ptr<Renderer>& out) {
    out = std::make_unique<OracleRenderer>(model.as_written(), o.renderer);
    return Status::success();
}

Status create_gpu(const Model& model, const BackendOptions& o, std::unique_ptr<Renderer>& out) {
    // May fail (no GL 4.3 context, a tree too deep for the GPU stack): the message says why.
    std::unique_ptr<GpuRenderer> gpu;
    if (Status st = GpuRenderer::create(model.scene, o.renderer, gpu); !st.ok) return st;
    out = std::move(gpu);
    return Status::success();
}

Status create_mesh(const Model& model, const BackendOptions& o, std::unique_ptr<Renderer>& out) {
    // CGAL's exact evaluation, the ground truth: slow the first time, then read from the cache.
    ground_truth::EvaluateOptions eo;
    eo.progress = o.progress;
    eo.limits = model.limits;
    ground_truth::EvaluatedMesh mesh;
    if (Status st = ground_truth::evaluate(model.tree, eo, mesh); !st.ok) return st;
    if (o.diagnostics) o.diagnostics->insert(o.diagnostics->end(), mesh.warnings.begin(), mesh.warnings.end());
    out = std::make_unique<MeshRenderer>(model.scene, std::move(mesh.mesh), std::move(mesh.face_leaf), o.renderer);
    return Status::success();
}

BackendTraits traits(bool exact, bool needs_gl, bool mesh, bool leaf_ids, bool as_written, bool runs_openscad,
                     bool moves_objects) {
    return BackendTraits{exact, needs_gl, mesh, leaf_ids, as_written, runs_openscad, moves_objects};
}

}  // namespace

const std::vector<Backend>& backends() {
    //                                          exact  gl     mesh   ids    written openscad moves
    static const std::vector<Backend> table{
        {"cpu", "Embree user geometry + the single-hit CSG kernel, double precision (default)",
         traits(true, false, false, true, false, false, true), create_cpu},
        {"oracle", "every crossing of every primitive, classified by the tree: slow, exact, the tests' judge",
         traits(true, false, false, true, true, false, false), create_oracle},
        {"gpu", "the same kernel as an OpenGL 4.3 compute shader (headless EGL), float precision",
         traits(false, true, false, true, false, false, true), create_gpu},
        {"mesh", "the tree evaluated exactly by CGAL (cached on disk), the mesh ray-cast by Embree: the ground truth",
         traits(true, false, true, true, false, false, false), create_mesh},
        {"openscad", "OpenSCAD's own STL export of the model (the real openscad), ray-cast by Embree",
         traits(true, false, true, false, false, true, false), create_openscad_backend},
    };
    return table;
}

const Backend* find_backend(const std::string& name) {
    for (const Backend& b : backends())
        if (b.name == name) return &b;
    return nullptr;
}

std::string backend_names_text() {
    std::vector<std::string> names;
    for (const Backend& b : backends()) names.push_back(b.name);
    return joined(names);
}

const FlatScene& traced_scene(const Backend& backend, const Model& model) {
    return backend.traits.as_written ? model.as_written() : model.scene;
}

Status check_backend_name(const std::string& name, const std::string& flag) {
    if (find_backend(name)) return Status::success();
    return Status::error({}, flag + ": unknown renderer '" + name + "' (choose from " + backend_names_text() + ")");
}

Status create_backend(const std::string& name, const Model& model, const BackendOptions& options,
                      std::unique_ptr<Renderer>& out) {
    const Backend* b = find_backend(name);
    if (!b) return check_backend_name(name, "--renderer");
    return b->create(model, options, out);
}

}  // namespace csgray::pipeline
