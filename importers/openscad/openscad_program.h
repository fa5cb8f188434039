// How csgray runs the real openscad: which program, the -D values the user gave, and how long
// one run may take. One struct for the .scad reader, openscad's STL export (the `openscad`
// backend) and the pipeline's options, so a flag reaches every run of openscad the same way.
#pragma once
#include <string>
#include <vector>

namespace csgray::openscad {

struct OpenScadProgram {
    std::string openscad;              // the program; empty: `openscad` found on PATH
    std::vector<std::string> defines;  // "name=value", each passed as `-D name=value`
    int timeout_seconds = 120;         // per openscad run; the child is killed after it
    bool timeout_chosen = false;       // --openscad-timeout: every run gets exactly timeout_seconds

    std::string program() const { return openscad.empty() ? "openscad" : openscad; }
};

// A whole model's CGAL render and STL export (the `openscad` backend) takes minutes where the
// .csg export of a program takes seconds: its runs are allowed at least this long.
inline constexpr int kRenderTimeoutSeconds = 900;

}  // namespace csgray::openscad
