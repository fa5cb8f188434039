#include "cli/app.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>

#include "cli/bench_command.h"
#include "cli/command_support.h"
#include "cli/compare_command.h"
#include "cli/convert_command.h"
#include "cli/info_command.h"
#include "cli/render_command.h"
#include "cli/scene_command.h"
#include "cli/view_command.h"
#include "pipeline/names.h"

#ifndef CSGRAY_VERSION
#define CSGRAY_VERSION "unknown"
#endif

namespace csgray::cli {

namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// The exit code of a CLI11 parse outcome: help and --version succeed, everything else is usage.
int usage_exit(CLI::App& app, const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
        (void)app.exit(e);  // prints the help or version text
        return kExitOk;
    }
    std::fprintf(stderr, "csgray: %s\n", e.what());
    std::fprintf(stderr, "Run 'csgray --help' or 'csgray COMMAND --help' for usage.\n");
    return kExitUsage;
}

}  // namespace

const std::vector<std::string>& command_names() {
    static const std::vector<std::string> names{"render", "view", "compare", "convert", "info", "bench", "scene"};
    return names;
}

std::string nearest_command(const std::string& typed) {
    std::string best;
    size_t best_distance = 3;
    for (const std::string& name : command_names()) {
        size_t d = edit_distance(typed, name);
        if (d < best_distance || (typed.size() >= 3 && name.rfind(typed, 0) == 0 && best.empty())) {
            best_distance = std::min(d, best_distance);
            best = name;
        }
    }
    return best;
}

int run(int argc, char** argv) {
    CLI::App app{"csgray: ray-trace OpenSCAD and FreeCAD CSG models directly (no meshing)", "csgray"};
    app.require_subcommand(1);
    // "csgray version 0.4.0", worded as `openscad --version` words its "OpenSCAD version 2021.01";
    // on standard output (openscad writes it to standard error) so that $(csgray --version) works.
    app.set_version_flag("--version", std::string("csgray version ") + CSGRAY_VERSION, "Print csgray's version and exit");
    std::string exit_help = "Exit codes:";
    for (const ExitCodeRow& row : exit_code_table()) exit_help += "\n  " + std::to_string(row.code) + "  " + row.meaning;
    app.footer(exit_help);
    CliContext context;
    add_limits_options(app, context.limits);  // first: the commands inherit its fallthrough
    add_render_command(app, context);
    add_view_command(app, context);
    add_compare_command(app, context);
    add_convert_command(app, context);
    add_info_command(app, context);
    add_bench_command(app, context);
    add_scene_command(app, context);

    // A mistyped command would otherwise read as "A subcommand is required".
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.empty() || arg[0] == '-') {
            // A limit flag's value is the next word, not a command.
            if (arg.rfind("--max-", 0) == 0 && arg.find('=') == std::string::npos) ++i;
            continue;
        }
        if (std::find(command_names().begin(), command_names().end(), arg) != command_names().end()) break;
        std::string near = nearest_command(arg);
        std::fprintf(stderr, "csgray: unknown command '%s'%s\n", arg.c_str(),
                     near.empty() ? "" : ("; did you mean '" + near + "'?").c_str());
        std::fprintf(stderr, "Commands: %s. Run 'csgray --help' for usage.\n", pipeline::joined(command_names()).c_str());
        return kExitUsage;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a command ran: its own exit code
    } catch (const CLI::ParseError& e) {
        return usage_exit(app, e);
    }
    return kExitOk;
}

}  // namespace csgray::cli
