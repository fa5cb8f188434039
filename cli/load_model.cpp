#include "cli/load_model.h"

#include <filesystem>

#include "core/flatten.h"
#include "importers/freecad/fcstd_reader.h"
#include "importers/native/csgb.h"
#include "importers/native/scene_json.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/scad_runner.h"

namespace csgray::cli {

Status load_tree(const std::string& path, Tree& tree, Diagnostics* warnings, const Limits& limits,
                 const openscad::ScadOptions& scad, openscad::Fidelity fidelity) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".csg") {
        openscad::CsgReadOptions csg;
        csg.fidelity = fidelity;
        csg.limits = limits;
        return openscad::read_csg_file(path, tree, warnings, csg);
    }
    if (ext == ".scad") {
        openscad::ScadOptions with_fidelity = scad;
        with_fidelity.fidelity = fidelity;
        with_fidelity.limits = limits;
        return openscad::read_scad_file(path, tree, warnings, with_fidelity);
    }
    if (ext == ".csgb") {
        native::CsgbReadOptions csgb;
        csgb.limits = limits;
        return native::read_csgb_file(path, tree, csgb);
    }
    if (ext == ".json") {
        native::JsonReadOptions json;
        json.limits = limits;
        return native::read_json_file(path, tree, json);
    }
    if (ext == ".fcstd") {
        freecad::FcstdReadOptions fc;
        fc.limits = limits;
        return freecad::read_fcstd_file(path, tree, warnings, fc);
    }
    return Status::error({path}, "unsupported input format '" + ext + "' (supported: .scad, .csg, .csgb, .json, .FCStd)");
}

Status load_model(const std::string& path, LoadedModel& out, const LoadOptions& options) {
    Status st = load_tree(path, out.tree, &out.warnings, options.limits, options.scad, options.fidelity);
    if (!st.ok) return st;
    out.scene = options.optimize ? optimizer::optimize(out.tree, &out.optimize_report) : flatten(out.tree);
    return Status::success();
}

}  // namespace csgray::cli
