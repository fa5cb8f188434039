// Input files to a flat scene, chosen by extension. The one place the CLI knows every importer.
#pragma once
#include <string>
#include <vector>

#include "core/flat_scene.h"
#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"
#include "importers/openscad/scad_runner.h"
#include "optimizer/optimize.h"

namespace csgray::cli {

struct LoadedModel {
    Tree tree;
    FlatScene scene;
    Diagnostics warnings;
    optimizer::OptimizeReport optimize_report;  // filled when optimized
};

struct LoadOptions {
    bool optimize = true;  // the paper's tree optimizer; --no-optimize turns it off
    openscad::ScadOptions scad;  // .scad input: --openscad PATH, -D name=value
    openscad::Fidelity fidelity = openscad::Fidelity::Smooth;  // .csg and .scad: --fidelity
    Limits limits;  // the --max-* flags (cli/limits_option.h), handed to every reader
};

// The tree alone (convert needs no flat scene); warnings are appended when given.
Status load_tree(const std::string& path, Tree& tree, Diagnostics* warnings, const Limits& limits,
                 const openscad::ScadOptions& scad = {},
                 openscad::Fidelity fidelity = openscad::Fidelity::Smooth);

Status load_model(const std::string& path, LoadedModel& out, const LoadOptions& options = {});

}  // namespace csgray::cli
