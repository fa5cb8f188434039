// The shadow of a triangle mesh on z = 0 (OpenSCAD's projection() without cut) as a few loops
// instead of one outline per face. OpenSCAD unions every face projected and turned
// counter-clockwise under the non-zero rule; handing Clipper thousands of small overlapping
// triangles costs it quadratic time (GEB.scad's three projections: 80 s).
#pragma once
#include <vector>

#include "core/tree.h"
#include "geometry/polygon2d.h"

namespace csgray::geometry {

// Loops whose non-zero union is exactly the non-zero union of the mesh's faces projected, each
// turned counter-clockwise (faces seen edge-on left out). Each face is a cycle of directed
// edges; an edge two faces use in opposite directions is cancelled, which changes no winding
// number anywhere, and what is left splits into closed loops. Loops may wind either way (holes
// of a patch run clockwise) and may cross: only for a non-zero union, never even-odd.
std::vector<Outline2d> mesh_shadow_loops(const TriangleMesh& mesh);

}  // namespace csgray::geometry
