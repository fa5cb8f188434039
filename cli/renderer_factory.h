// --renderer NAME -> a backend. Adding a backend means adding it here and to kRendererNames.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/flat_scene.h"
#include "core/renderer.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::cli {

const std::vector<std::string>& renderer_names();
// `tree`: the model as loaded (the same solid as `scene`); only `mesh` needs it, to evaluate it
// with CGAL (ground_truth/, cached on disk) before tracing the mesh.
Status make_renderer(const std::string& name, const FlatScene& scene, const RendererOptions& options,
                     std::unique_ptr<Renderer>& out, const Tree* tree = nullptr);

}  // namespace csgray::cli
