// A tree to a file, the format chosen by extension or forced by name (`--to`): the one place the
// CLI knows every writer (input_formats.h is its mirror). Every format is written atomically.
#pragma once
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/output_target.h"
#include "core/status.h"
#include "core/tree.h"
#include "pipeline/names.h"

namespace csgray::pipeline {

struct SaveOptions {
    int width = 800, height = 600;  // .pov: the fitted camera's aspect, as `render --size`
    std::string source_name;        // for the header comments of text formats
    std::string format;             // a name from save_formats() to override the extension; empty: by extension
    Limits limits;                  // mesh formats: --max-triangles for the faceted leaves
    OutputRule output;              // the output rule (core/output_target.h): --force, the inputs
};

// Whether `tree` has spheres, cones or tori, which a mesh of it (a mesh format, openscad's STL)
// only approximates by a tessellation.
bool has_curved_primitives(const Tree& tree);

struct OutputFormat {
    std::string name;         // "fcstd": what --to takes
    std::string extension;    // ".FCStd", compared without case
    std::string description;  // for help
};

// Every writer save_model has; help and errors are written from this table.
const std::vector<OutputFormat>& output_formats();

// The format names save_model accepts ("csg", "scad", "fcstd", ...), each also an extension.
const std::vector<std::string>& save_formats();

// ".csg, .scad, ..." and "csg, scad, ...", for help.
std::string save_extensions_text();
std::string save_formats_help();

// The format a path is written in: `forced` when given, else the path's extension; an error
// naming the path and the known formats when neither is one of save_formats().
Status save_format(const std::string& path, const std::string& forced, std::string& format);

// The error save_model would give for this path's format, before any work is done; for
// standard output ("-") also that the format is given (--to) and is text.
Status check_save_format(const std::string& path, const std::string& forced = {});

// Whether `format` is text (standard output, "-", takes only these: csg, scad, pov, json, off, obj).
bool is_text_format(const std::string& format);

// Everything save_model checks before any work: check_save_format, and the output rule for
// the path (never an input, no replacing without --force).
Status check_save_target(const std::string& path, const SaveOptions& options);

// The file's bytes in `format` (a name from save_formats()); `path` names it in messages.
Status encode_model(const std::string& path, const std::string& format, const Tree& tree, const SaveOptions& options,
                    Diagnostics* warnings, std::string& bytes);

// Lossy steps (a torus OpenSCAD can only facet, ...) append a warning naming what was
// approximated; notes on exact but non-parametric steps go there too. Both may be null.
// The bytes are written under `options.output` (core/output_target.h): "-" is standard output.
Status save_model(const std::string& path, const Tree& tree, const SaveOptions& options = {},
                  Diagnostics* warnings = nullptr);

}  // namespace csgray::pipeline
