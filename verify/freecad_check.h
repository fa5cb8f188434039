// Whether FreeCAD accepts an .FCStd: the real freecadcmd opens it, recomputes every object and
// reports objects left in error and shapes that are null or not valid (BRepCheck), plus the
// volume of the top-level shapes.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"

namespace csgray::verify {

struct FreecadCheckOptions {
    std::string freecadcmd;     // the program; empty: `freecadcmd` on PATH
    int timeout_seconds = 300;  // the child is killed after it
};

struct FreecadReport {
    int objects = 0;
    std::vector<std::string> tops;  // names of the objects nothing else uses
    double volume = 0;              // Shape.Volume summed over the tops
};

// `shown_as` names the file in messages (the check may run on a temporary copy). FreeCAD runs
// with HOME in a temporary folder: the user's macros and settings neither change the recompute
// nor get written.
Status check_with_freecad(const std::string& fcstd_path, const std::string& shown_as,
                          const FreecadCheckOptions& options, FreecadReport& report);

}  // namespace csgray::verify
