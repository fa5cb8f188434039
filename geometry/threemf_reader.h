// OpenSCAD 2021.01's 3MF import (its import_3mf.cc over lib3mf 1.8): every mesh object of the
// package's model, in resource order, its triangles over its vertices as the file winds them; the
// build items' transforms and component objects are not used, as there. Vertex positions are
// lib3mf's floats. Several mesh objects are several meshes (OpenSCAD unions them with CGAL; csgray
// traces them as the parts of that union).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::geometry {

// The meshes of a 3MF model part (the XML of 3D/3dmodel.model), each with only the vertices its
// triangles use. A triangle index out of range, a coordinate that is not a number and malformed XML
// are errors naming the line (lib3mf refuses such a model; OpenSCAD then warns and imports nothing).
Status parse_3mf_model(std::string_view xml, const std::string& display_name, const Limits& limits,
                       std::vector<TriangleMesh>& out);

// The package: the model part named by _rels/.rels' 3dmodel relationship (else 3D/3dmodel.model),
// read with the zip entry limits.
Status read_3mf_file(const std::string& path, const Limits& limits, std::vector<TriangleMesh>& out);

}  // namespace csgray::geometry
