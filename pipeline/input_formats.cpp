#include "pipeline/input_formats.h"

#include "importers/freecad/fcstd_reader.h"
#include "importers/native/csgb.h"
#include "importers/native/scene_json.h"
#include "ground_truth/mesh_boolean.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/scad_runner.h"
#include "pipeline/names.h"

namespace csgray::pipeline {

namespace {

Status read_csg(const std::string& path, const LoadOptions& o, Tree& out, Diagnostics& diagnostics,
                std::vector<OverlayTree>* overlays) {
    openscad::CsgReadOptions csg;
    csg.overlays = overlays;
    csg.limits = o.limits;
    csg.fidelity = o.fidelity;
    // What csgray cannot evaluate itself (projection(), a DXF import) goes to openscad, as for .scad.
    csg.subtrees.openscad_fallback = true;
    csg.subtrees.openscad = o.openscad;
    csg.subtrees.mesh_boolean = ground_truth::mesh_boolean;
    csg.subtrees.disk_cache_dir = o.subtree_cache_dir;
    csg.subtrees.progress = true;
    return openscad::read_csg_file(path, out, &diagnostics, csg);
}

Status read_scad(const std::string& path, const LoadOptions& o, Tree& out, Diagnostics& diagnostics,
                 std::vector<OverlayTree>* overlays) {
    openscad::ScadOptions scad;
    scad.overlays = overlays;
    static_cast<openscad::OpenScadProgram&>(scad) = o.openscad;
    scad.fidelity = o.fidelity;
    scad.limits = o.limits;
    scad.mesh_boolean = ground_truth::mesh_boolean;
    scad.disk_cache_dir = o.subtree_cache_dir;
    scad.progress = true;
    return openscad::read_scad_file(path, out, &diagnostics, scad);
}

Status read_csgb(const std::string& path, const LoadOptions& o, Tree& out, Diagnostics&, std::vector<OverlayTree>*) {
    native::CsgbReadOptions csgb;
    csgb.limits = o.limits;
    return native::read_csgb_file(path, out, csgb);
}

Status read_json(const std::string& path, const LoadOptions& o, Tree& out, Diagnostics&, std::vector<OverlayTree>*) {
    native::JsonReadOptions json;
    json.limits = o.limits;
    return native::read_json_file(path, out, json);
}

Status read_fcstd(const std::string& path, const LoadOptions& o, Tree& out, Diagnostics& diagnostics,
                  std::vector<OverlayTree>*) {
    freecad::FcstdReadOptions fc;
    fc.limits = o.limits;
    fc.mesh.cache_dir = o.brep_cache_dir;
    fc.mesh.progress = true;  // the OpenCASCADE phase reports on stderr once it takes over a second
    return freecad::read_fcstd_file(path, out, &diagnostics, fc);
}

}  // namespace

const std::vector<InputFormat>& input_formats() {
    static const std::vector<InputFormat> formats{
        {"scad", ".scad", "OpenSCAD program: the real openscad's .csg export, evaluated in csgray", read_scad},
        {"csg", ".csg", "OpenSCAD CSG tree (openscad's .csg export)", read_csg},
        {"fcstd", ".FCStd", "FreeCAD document (Part and PartDesign), read without FreeCAD", read_fcstd},
        {"csgb", ".csgb", "csgray's binary scene (docs/native_format.md)", read_csgb},
        {"json", ".json", "csgray's JSON scene (docs/native_format.md)", read_json},
    };
    return formats;
}

const InputFormat* input_format_for(const std::string& path) {
    std::string ext = lower_extension(path);
    for (const InputFormat& f : input_formats())
        if (lower(f.extension) == ext) return &f;
    return nullptr;
}

std::string input_extensions_text() {
    std::vector<std::string> extensions;
    for (const InputFormat& f : input_formats()) extensions.push_back(f.extension);
    return joined(extensions);
}

}  // namespace csgray::pipeline
