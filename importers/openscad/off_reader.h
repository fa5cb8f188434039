// Reading OFF (Object File Format), as OpenSCAD 2021.01's import("x.off") does (src/import_off.cc:
// CGAL's Polyhedron_3 OFF scanner), into a closed triangle mesh.
#pragma once
#include <string>
#include <string_view>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::openscad {

// The text form CGAL's scanner reads: the header keyword (OFF with the ST, C, N and 4 prefixes;
// 4 = homogeneous coordinates, divided by w; CGAL refuses a file without one, and so does this),
// then "vertices faces edges", then each
// vertex's x y z and each face's "n i0 ... i(n-1)". As in CGAL, whatever follows those numbers on
// their line (colours, normals, texture coordinates) is skipped, and '#' starts a comment.
// Binary OFF and nOFF are refused with a message.
//
// Faces keep their order and winding; a polygon face is split into triangles the way OpenSCAD's
// tessellator covers it: a convex face as a fan from its first corner, any other by ear clipping
// in the face's own plane (Newell normal). Vertices no face uses are dropped (CGAL's builder
// removes them). The result must be a closed, consistently oriented surface, or it is an error:
// CGAL's builder refuses non-manifold faces (OpenSCAD's import is then empty) but takes a
// surface with holes, which OpenSCAD imports as an open mesh and csgray cannot trace as a solid.
// An inward-facing surface is turned outward. Errors are located at `display_name`:line.
struct OffReadOptions {
    // The file's size (--max-file-bytes) and the declared face count and resulting triangles
    // (--max-triangles) are checked before anything is allocated for them.
    Limits limits;
};
Status parse_off(std::string_view data, const std::string& display_name, TriangleMesh& out,
                 const OffReadOptions& options = {});
Status read_off_file(const std::string& path, TriangleMesh& out, const OffReadOptions& options = {});

}  // namespace csgray::openscad
