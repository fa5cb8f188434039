// The importers, each behind one signature, chosen by extension. Help texts and the error for an
// unknown extension are written from this table, so they list exactly what is read.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"
#include "pipeline/model.h"

namespace csgray::pipeline {

// `overlays` (may be null) receives the preview-only subtrees of formats that have them (.scad, .csg).
using ReadTree = Status (*)(const std::string& path, const LoadOptions& options, Tree& out, Diagnostics& diagnostics,
                            std::vector<OverlayTree>* overlays);

struct InputFormat {
    std::string name;        // "csg"
    std::string extension;   // ".csg", compared without case
    std::string description;  // for help: "OpenSCAD CSG export"
    ReadTree read;
};

const std::vector<InputFormat>& input_formats();

// The format for a path's extension; null when none reads it.
const InputFormat* input_format_for(const std::string& path);

// ".scad, .csg, .FCStd, .csgb, .json": the extensions as users write them.
std::string input_extensions_text();

}  // namespace csgray::pipeline
