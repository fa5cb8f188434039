// Triangle meshes (CGAL's evaluated ground truth, or any closed TriangleMesh) to the common mesh
// formats, chosen by extension: STL (binary; ASCII on request), OFF, OBJ, PLY and VTK's .vtp.
// Files are written whole or not at all (core/atomic_file.h).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::exporters {

enum class MeshFormat { StlBinary, StlAscii, Off, Obj, Ply, Vtp };

// ".stl" (binary unless ascii_stl), ".off", ".obj", ".ply", ".vtp", case-insensitive; false for
// any other extension.
bool mesh_format_from_path(const std::string& path, MeshFormat& out, bool ascii_stl = false);
const char* to_string(MeshFormat format);

// `face_leaf` (optional, one per triangle: the input index of the leaf the face came from) is
// kept where the format has room for it: a PLY face property "leaf", a .vtp cell array "leaf",
// OBJ groups "g leaf_N". STL and OFF keep geometry only. STL stores float32 coordinates; the
// others round-trip doubles exactly.
Status write_mesh_file(const std::string& path, const TriangleMesh& mesh, MeshFormat format,
                       const std::vector<int32_t>* face_leaf = nullptr);

// The file's bytes without writing (Vtp encoded by VTK).
Status encode_mesh(const TriangleMesh& mesh, MeshFormat format, const std::vector<int32_t>* face_leaf, std::string& out);

}  // namespace csgray::exporters
