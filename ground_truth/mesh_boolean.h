// Booleans of closed triangle meshes by CGAL's exact corefinement, for the OpenSCAD subtree
// evaluation: a 3D difference or intersection below a hull, minkowski, resize or projection needs
// the mesh of its result, as OpenSCAD computes it with CGAL. Kept here, with the rest of CGAL;
// the importer gets it as a function (SubtreeEvaluationOptions::mesh_boolean) from the pipeline.
#pragma once
#include <vector>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::ground_truth {

// `children[i]` is one operand, the union of its parts. Difference: the first minus the others;
// OpenSCAD's empty-operand rules (an empty first child empties a difference, an empty child an
// intersection). The result is closed and outward, or empty.
Status mesh_boolean(NodeKind op, const std::vector<std::vector<TriangleMesh>>& children, TriangleMesh& out);

}  // namespace csgray::ground_truth
