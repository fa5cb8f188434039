// VTK's XML PolyData (.vtp), through VTK 9's own writer, so ParaView opens the mesh. VTK itself
// is in libcsgray_vtp.so (vtp_module.h), opened on the first .vtp; an error names the module
// when it cannot be opened.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::exporters {

Status write_vtp_file(const std::string& path, const TriangleMesh& mesh, const std::vector<int32_t>* face_leaf);
// The file's bytes without writing them.
Status encode_vtp(const TriangleMesh& mesh, const std::vector<int32_t>* face_leaf, std::string& out);

}  // namespace csgray::exporters
