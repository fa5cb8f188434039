// `convert --verify`: the output is written to a hidden sibling file, opened by the real
// program that will read it (freecadcmd for .FCStd, openscad for .csg/.scad), and renamed to
// its name only when that program accepts it; on any failure nothing is left behind.
#pragma once
#include <string>
#include <vector>

#include "pipeline/save_model.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::pipeline {

struct VerifyOptions {
    std::string freecadcmd;  // empty: on PATH
    std::string openscad;    // empty: on PATH
    int timeout_seconds = 300;
};

// The error --verify gives for this output format before any work is done (only .FCStd, .csg
// and .scad have a program to check them).
Status check_verifiable(const std::string& path, const std::string& forced_format);

// save_model, checked: `summary` says what the checking program found.
Status save_verified(const std::string& path, const Tree& tree, const SaveOptions& options, const VerifyOptions& verify,
                     Diagnostics* warnings, std::string& summary);

}  // namespace csgray::pipeline
