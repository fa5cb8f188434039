// Evaluating a .csg subtree that is not plain CSG (hull, minkowski, resize, linear_extrude,
// rotate_extrude, 2D shapes and booleans, offset, text, import, surface) inside csgray, the way
// OpenSCAD 2021.01's GeometryEvaluator does, with the libraries it uses (geometry/). A node it
// cannot evaluate (a 3D difference below a hull, projection(), a DXF import, ...) is reported as
// unsupported, and the caller hands the whole subtree to openscad instead.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"
#include "importers/openscad/csg_arguments.h"
#include "importers/openscad/subtree.h"

namespace csgray::openscad {

struct InProcessContext {
    const ReadContext& diag;    // file for locations, warnings, limits
    std::string base_dir;       // import() and surface() paths are relative to this folder
    MeshBoolean mesh_boolean;   // unset: a 3D boolean below a mesh-making node is unsupported
};

// Evaluates `tree`. On success `handled` says whether it could: false with `unsupported` naming
// the first node it cannot evaluate (the result is then unspecified). A failed Status is an error
// in the model itself (a rotate_extrude crossing the axis, an unreadable import), located at its
// statement.
Status evaluate_in_process(const Subtree& tree, const InProcessContext& context, EvaluatedSubtree& out,
                           bool& handled, std::string& unsupported);

}  // namespace csgray::openscad
