// `--renderer openscad`: OpenSCAD's own CGAL evaluation of the model (its STL export, by the real
// openscad) ray-cast by Embree. The independent judge csgray shares no geometry code with.
#pragma once
#include <memory>

#include "core/renderer.h"
#include "pipeline/backends.h"

namespace csgray::pipeline {

// .scad and .csg input is given to openscad as it is; any other model is written as .csg first
// (so a torus becomes OpenSCAD's rotate_extrude, faceted as OpenSCAD facets it).
Status create_openscad_backend(const Model& model, const BackendOptions& options, std::unique_ptr<Renderer>& out);

}  // namespace csgray::pipeline
