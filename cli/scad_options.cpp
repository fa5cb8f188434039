#include "cli/scad_options.h"

namespace csgray::cli {

void add_scad_options(CLI::App& cmd, std::string& program, std::vector<std::string>& defines) {
    cmd.add_option("--openscad", program, "The openscad program for .scad input (default: openscad on PATH)");
    // One value per -D (repeat the flag for more), so `-D a=1 model.scad` keeps the positional.
    cmd.add_option("-D", defines, "For .scad input: set a variable, name=value (passed to openscad as -D)")
        ->allow_extra_args(false);
}

}  // namespace csgray::cli
