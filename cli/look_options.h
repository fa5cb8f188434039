// The look flags render, compare and view share, as openscad takes them: --colorscheme NAME,
// --preview (the default: cut faces in the scheme's cut colour, color() as given) and --render
// (OpenSCAD's final look: every surface the scheme's CGAL face colour).
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "core/color_scheme.h"
#include "core/status.h"

namespace csgray::cli {

struct LookArgs {
    std::string colorscheme;  // empty: Cornfield, or FreeCAD's look for a .FCStd document
    bool preview = false, render = false;
};

void add_look_options(CLI::App& cmd, LookArgs& args);

// The look for `input`; an unknown scheme or --render with --preview is the command line's fault.
Status resolve_look(const LookArgs& args, const std::string& input, Look& out);

}  // namespace csgray::cli
