// Reading STL (ASCII or binary), as `openscad -o x.stl` writes it, into a closed triangle mesh.
#pragma once
#include <string>
#include <string_view>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::openscad {

// STL stores every triangle with its own three corners; equal corners are welded (exactly
// equal coordinates, as OpenSCAD writes each vertex with the same digits every time) so that the
// mesh is closed. Degenerate triangles (two equal corners) are dropped. The orientation is made
// outward by the sign of the enclosed volume, whatever the file's winding. An empty file or one
// with no triangles gives an empty mesh. Errors name `display_name` (and a line for ASCII).
struct StlReadOptions {
    // The file's size (--max-file-bytes, read_stl_file) and the triangle count (--max-triangles,
    // before they are stored) are checked against these.
    Limits limits;
};
Status parse_stl(std::string_view data, const std::string& display_name, TriangleMesh& out,
                 const StlReadOptions& options = {});
Status read_stl_file(const std::string& path, TriangleMesh& out, const StlReadOptions& options = {});

}  // namespace csgray::openscad
