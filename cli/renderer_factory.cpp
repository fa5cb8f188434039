#include "cli/renderer_factory.h"

#include "cpu_reference/embree_renderer.h"
#include "cpu_reference/mesh_renderer.h"
#include "ground_truth/ground_truth.h"
#include "gpu_renderer/gpu_renderer.h"
#include "oracle/oracle_renderer.h"

namespace csgray::cli {

const std::vector<std::string>& renderer_names() {
    static const std::vector<std::string> names{"cpu", "oracle", "gpu", "mesh"};
    return names;
}

Status make_renderer(const std::string& name, const FlatScene& scene, const RendererOptions& options,
                     std::unique_ptr<Renderer>& out, const Tree* tree) {
    if (name == "cpu") {
        out = std::make_unique<EmbreeRenderer>(scene, options);
    } else if (name == "oracle") {
        out = std::make_unique<OracleRenderer>(scene, options);
    } else if (name == "gpu") {
        // May fail (no GL 4.3 context, a tree too deep for the GPU stack): the message says why.
        std::unique_ptr<GpuRenderer> gpu;
        if (Status st = GpuRenderer::create(scene, options, gpu); !st.ok) return st;
        out = std::move(gpu);
    } else if (name == "mesh") {
        if (!tree) return Status::error({}, "internal: the mesh renderer needs the model's tree (make_renderer's tree argument)");
        // CGAL's exact evaluation, the ground truth: slow the first time, then read from the cache.
        ground_truth::EvaluateOptions eo;
        eo.progress = true;
        ground_truth::EvaluatedMesh mesh;
        if (Status st = ground_truth::evaluate(*tree, eo, mesh); !st.ok) return st;
        out = std::make_unique<MeshRenderer>(scene, std::move(mesh.mesh), std::move(mesh.face_leaf), options);
    } else {
        return Status::error({}, "unknown renderer '" + name + "' (choose cpu, oracle, gpu or mesh)");
    }
    return Status::success();
}

}  // namespace csgray::cli
