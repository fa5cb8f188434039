#include "exporters/mesh/vtp_writer.h"

#include "core/atomic_file.h"
#include "core/module_loader.h"
#include "exporters/mesh/vtp_module.h"

namespace csgray::exporters {

Status encode_vtp(const TriangleMesh& mesh, const std::vector<int32_t>* face_leaf, std::string& out) {
    // VTK itself is in libcsgray_vtp.so (vtp_module.h), loaded on the first .vtp.
    void* address = nullptr;
    if (Status st = module_symbol({}, kVtpModuleFile, kVtpEntrySymbol, address); !st.ok) return st;
    const VtpEntryPoints* vtp = reinterpret_cast<const VtpEntryPoints* (*)()>(address)();
    if (!vtp || vtp->size != sizeof(VtpEntryPoints))
        return Status::error({}, std::string("csgray's module ") + module_directory() + "/" + kVtpModuleFile +
                                     " is from another build of csgray (rebuild it)");
    return vtp->encode_vtp(mesh, face_leaf, out);
}

Status write_vtp_file(const std::string& path, const TriangleMesh& mesh, const std::vector<int32_t>* face_leaf) {
    std::string bytes;
    if (Status st = encode_vtp(mesh, face_leaf, bytes); !st.ok) return st.where.file = path, st;
    return write_file_atomically(path, bytes);
}

}  // namespace csgray::exporters
