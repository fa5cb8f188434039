// Every way to trace a Model, by name (`--renderer NAME`), with what it needs and guarantees.
// Commands, compare's tolerances and the help texts read this table; nothing else tells
// backends apart.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/renderer.h"
#include "core/status.h"
#include "pipeline/model.h"

namespace csgray::pipeline {

struct BackendTraits {
    bool exact = true;        // double precision; false: float (ids agree on ~99.9% of pixels)
    bool needs_gl = false;    // an OpenGL 4.3 context (EGL headless, or a window)
    bool mesh = false;        // traces a triangle mesh of the model, not its CSG tree: curved
                              // surfaces are a tessellation of them
    bool leaf_ids = true;     // hits name the primitive they lie on (else id -1)
    bool as_written = false;  // traces the tree as written, ignoring the optimizer (the oracle)
    bool runs_openscad = false;  // needs the openscad program
    bool moves_objects = true;   // Renderer::set_object_transforms works (--animate)

    // Whether the backend reads Model::tree (a mesh is evaluated from it, or it is traced as
    // written), so a caller may drop the tree once the flat scene exists otherwise.
    bool needs_tree() const { return mesh || as_written; }
};

struct BackendOptions {
    RendererOptions renderer;  // --threads, --max-iterations
    OpenScadProgram openscad;  // the `openscad` backend: which program and -D; its run is allowed
                               // at least openscad::kRenderTimeoutSeconds
    bool progress = true;      // slow preparation (CGAL, openscad) reports on stderr
    Diagnostics* diagnostics = nullptr;  // where a backend's warnings go (CGAL's rounding notes); may be null
};

struct Backend {
    std::string name;     // "cpu"
    std::string summary;  // for help: "Embree + the single-hit CSG kernel (default)"
    BackendTraits traits;
    // The renderer keeps references into `model`, which must outlive it.
    Status (*create)(const Model& model, const BackendOptions& options, std::unique_ptr<Renderer>& out);
};

const std::vector<Backend>& backends();

// Null for an unknown name.
const Backend* find_backend(const std::string& name);

// The scene the backend's hits index (for shading, fitting the camera, --stats): the model's
// traced scene, or the tree as written for a backend that judges the optimizer.
const FlatScene& traced_scene(const Backend& backend, const Model& model);

// "cpu, oracle, gpu, mesh, openscad".
std::string backend_names_text();

// An error for `name` if no backend has it, listing the names.
Status check_backend_name(const std::string& name, const std::string& flag);

// find_backend + create, with the unknown-name error.
Status create_backend(const std::string& name, const Model& model, const BackendOptions& options,
                      std::unique_ptr<Renderer>& out);

}  // namespace csgray::pipeline
