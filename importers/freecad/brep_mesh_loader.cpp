// brep_to_mesh_in_process for the executable: the OCCT code itself is in libcsgray_occt.so
// (brep_occt_module.h), loaded here on first use.
#include "importers/freecad/brep_mesh.h"
#include "importers/freecad/brep_occt_module.h"

namespace csgray::freecad {

Status brep_to_mesh_in_process(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                               TriangleMesh& mesh, BrepInfo& info, bool binary) {
    const OcctReaderEntryPoints* occt = nullptr;
    if (Status st = occt_reader(where, occt); !st.ok) return st;
    return occt->brep_to_mesh(brep, where, options, mesh, info, binary);
}

}  // namespace csgray::freecad
