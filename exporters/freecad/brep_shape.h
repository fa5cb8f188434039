// The world-space solid of one leaf as OCCT BRep text (what FreeCAD keeps in PartShapeN.brp),
// for the leaves no Part primitive with a Placement can hold. Exact, not tessellated:
//  - boxes (any affine: a parallelepiped), convex polyhedra and meshes: planar polygon faces
//    through the transformed vertices, sewn into a shell and closed into an outward solid;
//  - cones and tori under a map with shear or unequal scales: OCCT's primitive in csgray's local
//    frame, mapped by BRepBuilderAPI_GTransform (which converts it to NURBS first; rational
//    B-splines hold an affine image of a quadric or torus exactly).
#pragma once
#include <string>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::exporters::freecad {

// Fails (naming the primitive) when the result is not a valid closed solid, e.g. an open mesh.
Status primitive_brep(const Tree& tree, const Primitive& p, std::string& brep_text);

}  // namespace csgray::exporters::freecad
