#include "cli/load_model.h"

#include <filesystem>

#include "core/flatten.h"
#include "core/limits.h"
#include "importers/freecad/fcstd_reader.h"
#include "importers/native/csgb.h"
#include "importers/native/scene_json.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/scad_runner.h"

namespace csgray::cli {

Status load_tree(const std::string& path, Tree& tree, std::vector<Status>* warnings,
                 const openscad::ScadOptions& scad, openscad::Fidelity fidelity) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".csg") {
        openscad::CsgReadOptions csg;
        csg.fidelity = fidelity;
        return openscad::read_csg_file(path, tree, warnings, csg);
    }
    if (ext == ".scad") {
        openscad::ScadOptions with_fidelity = scad;
        with_fidelity.fidelity = fidelity;
        return openscad::read_scad_file(path, tree, warnings, with_fidelity);
    }
    if (ext == ".csgb") return native::read_csgb_file(path, tree);
    if (ext == ".json") return native::read_json_file(path, tree);
    if (ext == ".fcstd") {
        // The configured limits (--max-zip-entry-bytes, --max-zip-total-bytes, --max-nodes) in
        // the FreeCAD reader's own terms; it checks them before inflating or building.
        freecad::FcstdReadOptions fc;
        fc.archive.max_entry_bytes = limits().zip_entry_bytes;
        fc.archive.max_total_bytes = limits().zip_total_bytes;
        fc.document.max_objects = limits().nodes;
        fc.max_primitives = limits().nodes;
        return freecad::read_fcstd_file(path, tree, warnings, fc);
    }
    return Status::error({path}, "unsupported input format '" + ext + "' (supported: .scad, .csg, .csgb, .json, .FCStd)");
}

Status load_model(const std::string& path, LoadedModel& out, const LoadOptions& options) {
    Status st = load_tree(path, out.tree, &out.warnings, options.scad, options.fidelity);
    if (!st.ok) return st;
    out.scene = options.optimize ? optimizer::optimize(out.tree, &out.optimize_report) : flatten(out.tree);
    return Status::success();
}

}  // namespace csgray::cli
