#include "pipeline/save_model.h"

#include "pipeline/names.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "core/camera.h"
#include "core/flatten.h"
#include "exporters/freecad/fcstd_writer.h"
#include "exporters/mesh/mesh_writer.h"
#include "ground_truth/ground_truth.h"
#include "exporters/openscad/csg_writer.h"
#include "exporters/povray/pov_writer.h"
#include "importers/native/csgb.h"
#include "importers/native/scene_json.h"

namespace csgray::pipeline {

namespace {

size_t torus_count(const Tree& tree) {
    size_t n = 0;
    for (const Primitive& p : tree.primitives) n += p.kind == PrimitiveKind::Torus;
    return n;
}

// Formats with one colour per leaf keep a face-coloured mesh (TriangleMesh::triangle_colors, a
// FreeCAD DiffuseColor) in its primitive's colour, which the FreeCAD reader makes the dominant
// face colour: one warning per such leaf, naming its object.
void warn_face_colors(const std::string& path, const Tree& tree, Diagnostics* warnings) {
    if (!warnings) return;
    for (const Primitive& p : tree.primitives)
        if (p.kind == PrimitiveKind::Mesh && p.shape < tree.meshes.size() && !tree.meshes[p.shape].triangle_colors.empty())
            warnings->push_back(Diagnostic::warning(
                {path, 0, 0, p.where.object.empty() ? p.where.to_string() : p.where.object},
                "per-face colours written as one colour, the one most faces have"));
}

Status encode_fcstd(const std::string& path, const Tree& tree, const SaveOptions& options, Diagnostics* warnings,
                    std::string& bytes) {
    warn_face_colors(path, tree, warnings);
    exporters::FcstdWriteOptions o;
    if (!options.source_name.empty()) o.comment = "written by csgray from " + options.source_name;
    // FreeCAD shows the label as the document's name: the output's, or the source's for a stream.
    const std::string named = is_stdout_path(path) && !options.source_name.empty() ? options.source_name : path;
    o.document_label = std::filesystem::path(named).stem().string();
    exporters::FcstdReport report;
    if (Status st = exporters::write_fcstd_bytes(tree, bytes, o, &report); !st.ok) {
        if (st.where.file.empty()) return Status::error({path, 0, 0, st.where.object}, "cannot write: " + st.message);
        return Status::error(st.where, "cannot write " + path + ": " + st.message);
    }
    if (warnings && report.brep_features > 0) {
        std::string names = joined(report.brep_names);
        if (report.brep_features > report.brep_names.size()) names += ", ...";
        // Exact, but no longer editable by parameters: worth telling, not worth failing.
        warnings->push_back(Diagnostic::note({path}, std::to_string(report.brep_features) +
                                                      " leaves stored as exact but fixed BRep shapes (Part::Feature), since a Placement "
                                                      "cannot hold their shear or unequal scale, or they are polyhedra/meshes: " +
                                                      names));
    }
    return Status::success();
}

// Meshes: the tree evaluated by CGAL's exact booleans (ground_truth/), curved leaves inscribed
// to the ground truth's default chord error, then encoded in the mesh format.
Status encode_mesh_model(const std::string& path, exporters::MeshFormat mesh_format, const Tree& tree, const Limits& limits,
                         Diagnostics* warnings, std::string& bytes) {
    ground_truth::EvaluateOptions o;
    o.limits = limits;
    // The cache render and compare use: a second conversion of the same tree, or a conversion
    // after a mesh render, skips CGAL (--no-cache turns it off: disable_mesh_cache()).
    o.use_cache = true;
    o.progress = true;
    ground_truth::EvaluatedMesh evaluated;
    if (Status st = ground_truth::evaluate(tree, o, evaluated); !st.ok) return st;
    if (warnings) warnings->insert(warnings->end(), evaluated.warnings.begin(), evaluated.warnings.end());
    if (has_curved_primitives(tree) && warnings) {
        char tol[64];
        std::snprintf(tol, sizeof tol, "%.3g", evaluated.chord_error);
        warnings->push_back(Diagnostic::warning({path}, "spheres, cones and tori approximated by inscribed triangles (chord error " +
                                                      std::string(tol) + "); the solid's volume is " +
                                                      std::to_string(evaluated.volume)));
    }
    if (Status st = exporters::encode_mesh(evaluated.mesh, mesh_format, &evaluated.face_leaf, bytes); !st.ok)
        return st.where.file = path, st;
    return Status::success();
}

}  // namespace

bool has_curved_primitives(const Tree& tree) {
    for (const Primitive& p : tree.primitives)
        if (p.kind == PrimitiveKind::Sphere || p.kind == PrimitiveKind::Cone || p.kind == PrimitiveKind::Torus) return true;
    return false;
}

const std::vector<OutputFormat>& output_formats() {
    static const std::vector<OutputFormat> formats{
        {"csg", ".csg", "OpenSCAD CSG tree"},
        {"scad", ".scad", "OpenSCAD program"},
        {"pov", ".pov", "POV-Ray scene"},
        {"csgb", ".csgb", "csgray's binary scene"},
        {"json", ".json", "csgray's JSON scene"},
        {"fcstd", ".FCStd", "FreeCAD document (Part primitives and booleans)"},
        {"stl", ".stl", "mesh evaluated by CGAL"},
        {"off", ".off", "mesh evaluated by CGAL"},
        {"obj", ".obj", "mesh evaluated by CGAL"},
        {"ply", ".ply", "mesh evaluated by CGAL"},
        {"vtp", ".vtp", "mesh evaluated by CGAL, for ParaView"},
    };
    return formats;
}

const std::vector<std::string>& save_formats() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const OutputFormat& f : output_formats()) n.push_back(f.name);
        return n;
    }();
    return names;
}

std::string save_extensions_text() {
    std::vector<std::string> extensions;
    for (const OutputFormat& f : output_formats()) extensions.push_back(f.extension);
    return joined(extensions);
}

std::string save_formats_help() { return joined(save_formats()); }

Status save_format(const std::string& path, const std::string& forced, std::string& format) {
    format = forced.empty() ? lower_extension(path) : lower(forced);
    if (!format.empty() && format[0] == '.') format.erase(0, 1);
    for (const std::string& f : save_formats())
        if (f == format) return Status::success();
    if (!forced.empty()) return Status::error({path}, "unsupported output format '" + forced + "' given to --to (supported: " + joined(save_formats()) + ")");
    return Status::error({path}, "unsupported output format '" + lower_extension(path) + "' (supported: " +
                                     save_extensions_text() + "; or force one with --to)");
}

Status check_save_format(const std::string& path, const std::string& forced) {
    if (is_stdout_path(path) && forced.empty())
        return Status::error({path}, "writing to standard output needs the format: add --to (" + save_formats_help() + ")");
    std::string format;
    if (Status st = save_format(path, forced, format); !st.ok) return st;
    if (is_stdout_path(path) && !is_text_format(format))
        return Status::error({path}, "'" + format +
                                         "' is a binary format; write it to a file (standard output takes csg, scad, pov, json, off, obj)");
    return Status::success();
}

bool is_text_format(const std::string& format) {
    for (const char* f : {"csg", "scad", "pov", "json", "off", "obj"})
        if (format == f) return true;
    return false;
}

Status check_save_target(const std::string& path, const SaveOptions& options) {
    if (Status st = check_save_format(path, options.format); !st.ok) return st;
    OutputTarget target;
    return resolve_output(path, options.output, target);
}

Status encode_model(const std::string& path, const std::string& format, const Tree& tree, const SaveOptions& options,
                    Diagnostics* warnings, std::string& bytes) {
    bytes.clear();
    if (format == "csg" || format == "scad") {
        exporters::CsgWriteOptions o;
        if (!options.source_name.empty()) o.header_comment = "written by csgray from " + options.source_name;
        if (size_t tori = torus_count(tree); tori > 0 && warnings)
            warnings->push_back(Diagnostic::warning({path}, std::to_string(tori) + " torus leaves written as rotate_extrude of a circle: OpenSCAD facets them ($fn = " +
                                                          std::to_string(o.fragments) + ")"));
        warn_face_colors(path, tree, warnings);
        if (Status st = exporters::write_csg_text(tree, bytes, o); !st.ok) return Status::error({path}, "cannot write: " + st.message);
        return Status::success();
    }
    if (format == "pov") {
        // The camera csgray's render would fit by default, on the same Cameron bounds.
        exporters::PovOptions o;
        o.width = options.width, o.height = options.height;
        o.camera = fit_camera(flatten(tree).bounds, options.width, options.height);
        o.source_name = options.source_name;
        if (Status st = exporters::write_pov_text(tree, o, bytes); !st.ok) return Status::error({path}, "cannot write: " + st.message);
        return Status::success();
    }
    if (format == "fcstd") return encode_fcstd(path, tree, options, warnings, bytes);
    if (exporters::MeshFormat mesh; exporters::mesh_format_from_path("x." + format, mesh))
        return encode_mesh_model(path, mesh, tree, options.limits, warnings, bytes);
    if (format == "csgb") return native::encode_csgb(tree, path, bytes);
    return native::encode_json(tree, path, bytes);
}

Status save_model(const std::string& path, const Tree& tree, const SaveOptions& options, Diagnostics* warnings) {
    std::string format;
    if (Status st = check_save_target(path, options); !st.ok) return st;
    if (Status st = save_format(path, options.format, format); !st.ok) return st;
    std::string bytes;
    if (Status st = encode_model(path, format, tree, options, warnings, bytes); !st.ok) return st;
    return write_output(path, bytes, options.output);
}

}  // namespace csgray::pipeline
