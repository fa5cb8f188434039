// primitive_brep for the executable: the OCCT code is in libcsgray_occt.so
// (importers/freecad/brep_occt_module.h), loaded on the first BRep leaf a writer meets.
#include "exporters/freecad/brep_shape.h"
#include "importers/freecad/brep_occt_module.h"

namespace csgray::exporters::freecad {

Status primitive_brep(const Tree& tree, const Primitive& p, std::string& brep_text) {
    const csgray::freecad::OcctWriterEntryPoints* occt = nullptr;
    if (Status st = csgray::freecad::occt_writer({}, occt); !st.ok) return st;
    return occt->primitive_brep(tree, p, brep_text);
}

}  // namespace csgray::exporters::freecad
