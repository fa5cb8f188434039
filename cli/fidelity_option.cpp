#include "cli/fidelity_option.h"

#include <map>
#include <string>

namespace csgray::cli {

void add_fidelity_option(CLI::App& cmd, openscad::Fidelity& out, const std::string& description) {
    static const std::map<std::string, openscad::Fidelity> names{{"smooth", openscad::Fidelity::Smooth},
                                                                 {"faceted", openscad::Fidelity::Faceted}};
    cmd.add_option("--fidelity", out,
                   !description.empty() ? description
                                        : "For .csg/.scad input: smooth (exact spheres and cones) or faceted (OpenSCAD's "
                                          "own tessellation from $fn/$fa/$fs, as convex polyhedra)")
        ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
        ->default_str(out == openscad::Fidelity::Faceted ? "faceted" : "smooth");
}

}  // namespace csgray::cli
