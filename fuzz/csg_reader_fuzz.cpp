// libFuzzer target: OpenSCAD .csg text -> Tree -> flat scene. The flattening runs too because a
// tree the reader accepts (odd transforms, empty operands, huge $fn) must also be safe to lay out.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/flatten.h"
#include "importers/openscad/csg_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    for (auto fidelity : {csgray::openscad::Fidelity::Smooth, csgray::openscad::Fidelity::Faceted}) {
        csgray::openscad::CsgReadOptions options;
        options.fidelity = fidelity;
        // Small tessellations keep each input fast; the limit's own check is what is fuzzed.
        options.limits.mesh_triangles = 512;
        csgray::Tree tree;
        csgray::Diagnostics warnings;
        if (csgray::openscad::parse_csg(text, "fuzz.csg", tree, &warnings, options).ok) (void)csgray::flatten(tree);
    }
    return 0;
}
