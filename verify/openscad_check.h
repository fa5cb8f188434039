// Whether OpenSCAD accepts a .csg or .scad: the real openscad reads it and exports its CSG tree
// (the importer's own path, importers/openscad/scad_runner.h), and any ERROR it prints fails it.
#pragma once
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/status.h"

namespace csgray::verify {

struct OpenscadCheckOptions {
    std::string openscad;  // the program; empty: `openscad` on PATH
    int timeout_seconds = 300;
    Limits limits;  // reading back what openscad exported: the limits the model was loaded under
};

struct OpenscadReport {
    size_t primitives = 0;          // in the tree openscad exported back
    Diagnostics warnings;   // openscad's WARNING lines
};

Status check_with_openscad(const std::string& path, const std::string& shown_as, const OpenscadCheckOptions& options,
                           OpenscadReport& report);

}  // namespace csgray::verify
