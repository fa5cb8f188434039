// The `openscad` backend's geometry: OpenSCAD's own CGAL evaluation of a .scad or .csg file,
// exported as binary STL (`openscad --export-format binstl -o x.stl IN`; no X display needed) and
// read back as one closed mesh. It is the independent judge csgray shares no code with.
#pragma once
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::openscad {

struct OpenScadExportOptions {
    std::string openscad;              // the program; empty: `openscad` on PATH
    std::vector<std::string> defines;  // "name=value", each passed as -D
    int timeout_seconds = 900;         // CGAL on a large model takes minutes
    Limits limits;                     // the exported mesh: --max-file-bytes, --max-triangles
};

// `seconds` is openscad's wall time (parse, CGAL evaluation, export). An empty result (a 2D-only
// or empty model) is an error naming the file.
Status openscad_stl_mesh(const std::string& input, const OpenScadExportOptions& options, TriangleMesh& out,
                         double& seconds);

}  // namespace csgray::openscad
