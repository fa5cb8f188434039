// The `openscad` backend's geometry: OpenSCAD's own CGAL evaluation of a .scad or .csg file,
// exported as binary STL (`openscad --export-format binstl -o x.stl IN`; no X display needed) and
// read back as one closed mesh. It is the independent judge csgray shares no code with.
#pragma once
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"
#include "importers/openscad/openscad_program.h"

namespace csgray::openscad {

struct OpenScadExportOptions : OpenScadProgram {
    OpenScadExportOptions() { timeout_seconds = kRenderTimeoutSeconds; }
    Limits limits;  // the exported mesh: --max-file-bytes, --max-triangles
};

// `seconds` is openscad's wall time (parse, CGAL evaluation, export). An empty result (a 2D-only
// or empty model) is an error naming the file.
Status openscad_stl_mesh(const std::string& input, const OpenScadExportOptions& options, TriangleMesh& out,
                         double& seconds);

}  // namespace csgray::openscad
