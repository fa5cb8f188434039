// csgray: ray-trace OpenSCAD and FreeCAD CSG trees directly, without meshing.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <new>

#include "cli/bench_command.h"
#include "cli/compare_command.h"
#include "cli/info_command.h"
#include "cli/limits_option.h"
#include "cli/convert_command.h"
#include "cli/render_command.h"
#include "cli/scene_command.h"
#include "cli/view_command.h"

int main(int argc, char** argv) {
    CLI::App app{"csgray: ray-trace OpenSCAD CSG models directly (no meshing)"};
    app.require_subcommand(1);
    csgray::Limits limits;  // the --max-* flags; the commands read it when they run
    csgray::cli::add_limits_options(app, limits);  // first: the commands inherit its fallthrough
    csgray::cli::add_render_command(app, limits);
    csgray::cli::add_scene_command(app);
    csgray::cli::add_convert_command(app, limits);
    csgray::cli::add_info_command(app, limits);
    csgray::cli::add_bench_command(app, limits);
    csgray::cli::add_view_command(app, limits);
    csgray::cli::add_compare_command(app, limits);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // RuntimeError carries a subcommand's exit code; real parse errors print usage.
        return app.exit(e);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "csgray: out of memory (a smaller --size, or a smaller model)\n");
        return 1;
    } catch (const std::exception& e) {
        // A library's failure (Embree, TBB) becomes a message, not a core dump.
        std::fprintf(stderr, "csgray: %s\n", e.what());
        return 1;
    }
    return 0;
}
