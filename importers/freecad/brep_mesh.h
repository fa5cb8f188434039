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
    // How long one shape may take in the worker process before it is killed as a hang (OCCT
    // can loop on a damaged shape; the fuzz target lowers it below libFuzzer's own timeout).
    int timeout_seconds = 120;
};

// Reads an OCCT BRep: text (FreeCAD's default .brp) or, with `binary`, OCCT's binary form
// (FreeCAD's .bin, when its "save shapes as binary" option is on). On success `mesh` holds every solid's faces (empty when the shape has no
// solid: a sketch, a face, a wire). Runs in this process: OCCT does not validate its input, and
// a malformed BRep can crash it (fuzz/README.md), so files from strangers go through brep_to_mesh.
Status brep_to_mesh_in_process(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                               TriangleMesh& mesh, BrepInfo& info, bool binary = false);

// brep_to_mesh_in_process in a forked child, so that OCCT crashing or hanging on a malformed
// shape becomes an error naming the object (brep_isolation.cpp), never the end of this process.
Status brep_to_mesh(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                    TriangleMesh& mesh, BrepInfo& info, bool binary = false);


}  // namespace csgray::freecad
