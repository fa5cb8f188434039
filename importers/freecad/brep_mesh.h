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
    double volume = 0;          // OCCT's exact volume of the solids (GProp), when measured
    size_t open_edges = 0;      // after welding; 0 for a closed mesh
    // Per triangle of the mesh, the OCCT face it came from, numbered from 0 in the order of
    // TopExp::MapShapes(shape, TopAbs_FACE): the order FreeCAD's DiffuseColor lists its colours in
    // (PartGui::ViewProviderPartExt). Empty when not tessellated.
    std::vector<uint32_t> triangle_faces;
    uint32_t faces = 0;  // faces in that map
};

// The tessellation FreeCAD's view providers ask OCCT for (PartGui::ViewProviderPartExt):
// a chord deflection of Deviation percent of the mean bounding-box side, (dx + dy + dz) / 3,
// and AngularDeflection degrees between neighbouring facet normals. Each shown object's own
// values come from GuiDocument.xml when the GUI saved them; these are FreeCAD's defaults.
struct BrepTolerance {
    double deviation = 0.5;            // percent of the mean box side
    double angular_deflection = 28.5;  // degrees

    double chord(double dx, double dy, double dz) const { return (dx + dy + dz) / 300.0 * deviation; }
};

struct BrepPoolStats;

struct BrepMeshOptions {
    BrepTolerance tolerance;  // for objects whose GuiDocument.xml entry sets none
    bool tessellate = true;   // false: only read and measure
    // OCCT's exact volume (BrepInfo::volume) of a shape that is tessellated too; a shape only
    // read is always measured. Off by default: integrating B-spline faces can cost more than
    // meshing them, and only the stale-primitive check (which does not tessellate) needs it.
    bool measure_volume = false;
    bool in_parallel = false; // OCCT meshes the faces of one shape on several threads
    // How long all the shapes of one document may take together in the worker processes
    // before the ones still running are killed as hangs (OCCT can loop on a damaged shape; the
    // fuzz target lowers it below libFuzzer's own timeout). Per file, not per shape: a
    // document of many stalling shapes still ends after this.
    int timeout_seconds = 120;
    int workers = 0;         // worker processes at a time; 0: one per hardware thread
    std::string cache_dir;   // tessellations kept between processes (brep_cache.h); empty: none
    bool progress = false;   // a line on stderr about every second while shapes are read
    BrepPoolStats* stats = nullptr;  // when set, the pool adds what it did (tests, notes)
};

// Reads an OCCT BRep: text (FreeCAD's default .brp) or, with `binary`, OCCT's binary form
// (FreeCAD's .bin, when its "save shapes as binary" option is on). On success `mesh` holds every
// solid's faces (empty when the shape has no solid: a sketch, a face, a wire). Runs in this
// process: OCCT does not validate its input, and a malformed BRep can crash it
// (fuzz/README.md), so files from strangers go through the worker pool (brep_pool.h).
Status brep_to_mesh_in_process(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                               TriangleMesh& mesh, BrepInfo& info, bool binary = false);

// One shape through the worker pool (brep_pool.h): brep_to_mesh_in_process in a forked child,
// so that OCCT crashing or hanging on a malformed shape becomes an error naming the object,
// never the end of this process.
Status brep_to_mesh(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                    TriangleMesh& mesh, BrepInfo& info, bool binary = false);

}  // namespace csgray::freecad
