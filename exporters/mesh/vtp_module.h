// libcsgray_vtp.so, the only part of csgray linked against VTK, opened on the first .vtp write
// (core/module_loader.h) so no other command maps VTK's libraries. Its one exported symbol
// returns this table.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::exporters {

struct VtpEntryPoints {
    uint32_t size = sizeof(VtpEntryPoints);  // as the module was built: a stale module is refused
    Status (*encode_vtp)(const TriangleMesh& mesh, const std::vector<int32_t>* face_leaf, std::string& out) = nullptr;
};

inline constexpr const char* kVtpModuleFile = "libcsgray_vtp.so";
inline constexpr const char* kVtpEntrySymbol = "csgray_vtp_entry_points";

}  // namespace csgray::exporters
