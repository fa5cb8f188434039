// Any other FreeCAD shape: the stored BRep (PartShapeN.brp, OpenCASCADE's text format) read with
// OCCT, tessellated with BRepMesh and welded into one closed, outward triangle mesh.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::freecad {

struct BrepInfo {
    bool has_solid = false;
    double volume = 0;          // OCCT's exact volume of the solids (GProp)
    size_t open_edges = 0;      // after welding; 0 for a closed mesh
};

struct BrepMeshOptions {
    double relative_deflection = 5e-4;  // chord error, relative to the shape's box diagonal
    double angular_deflection = 0.08;   // radians between neighbouring facet normals
    bool tessellate = true;             // false: only read and measure
};

// Reads an OCCT BRep: text (FreeCAD's default .brp) or, with `binary`, OCCT's binary form
// (FreeCAD's .bin, when its "save shapes as binary" option is on). On success `mesh` holds every solid's faces (empty when the shape has no
// solid: a sketch, a face, a wire).
Status brep_to_mesh(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                    TriangleMesh& mesh, BrepInfo& info, bool binary = false);

}  // namespace csgray::freecad
