#include "cli/info_command.h"

#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "pipeline/model.h"
#include "core/flatten.h"
#include "optimizer/optimize.h"

namespace csgray::cli {

namespace {

struct InfoArgs {
    std::string input;
    bool no_optimize = false;
    bool type1_only = false;
    std::string reload;  // an edited version, loaded after the model in the same process
    pipeline::LoadOptions load;  // --openscad, -D, --fidelity; the optimizer runs here, not in the loader
};

void print_row(const char* label, const FlatScene& s, double seconds) {
    std::printf("%-10s %12zu %12zu %8u %12.2f %12u", label, s.primitives.size(), s.nodes.size(), s.height,
                optimizer::sah_cost(s), s.stack_bound);
    if (seconds >= 0) std::printf(" %12.3f", seconds);
    std::printf("\n");
}

int run_info(const InfoArgs& a, const CliContext& context) {
    pipeline::Model model;
    pipeline::LoadOptions options = a.load;
    options.limits = context.limits;
    options.optimize = false;
    if (Status st = pipeline::load(a.input, options, model); !st.ok) return fail(st);
    print_diagnostics(model.diagnostics);
    std::printf("%s\n", a.input.c_str());
    std::printf("load: %.3f s\n", model.read_seconds);
    if (!a.reload.empty()) {
        // As the viewer reloads a saved edit: the same process, so unchanged subtrees are cached.
        pipeline::Model edited;
        if (Status st = pipeline::load(a.reload, options, edited); !st.ok) return fail(st);
        print_diagnostics(edited.diagnostics);
        std::printf("reload %s: %.3f s\n", a.reload.c_str(), edited.read_seconds);
    }
    std::printf("%-10s %12s %12s %8s %12s %12s %12s\n", "tree", "primitives", "nodes", "height", "SAH cost",
                "stack bound", "optimize s");
    print_row("input", model.scene, -1);
    if (!a.no_optimize) {
        optimizer::OptimizeReport report;
        optimizer::OptimizeOptions optimize_options;
        optimize_options.type2_rotations = !a.type1_only;
        FlatScene optimized = optimizer::optimize(model.tree, &report, {}, optimize_options);
        print_row("optimized", optimized, report.seconds);
        if (report.fell_back) std::printf("optimizer fell back to the unoptimized tree: %s\n", report.why.c_str());
        std::printf("rotations: %llu (type 2: %llu)\n", (unsigned long long)report.rotations,
                    (unsigned long long)report.rotations_type2);
    }
    return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& app, const CliContext& context) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* cmd = app.add_subcommand(
        "info", "Print primitives, nodes, height, SAH cost, stack bound and optimize time, before and after");
    cmd->add_option("input", args->input, model_argument_help(true))->required();
    cmd->add_flag("--no-optimize", args->no_optimize, "Only describe the tree as written");
    cmd->add_flag("--type1-only", args->type1_only,
                  "Lower the height with associative (type 1) rotations only, to compare with the default, which "
                  "adds type 2 (docs/optimizer.md)");
    cmd->add_option("--reload", args->reload,
                    "Then load this file (an edited version of the model) in the same process, as the viewer reloads "
                    "a save, and print its load time: unchanged subtrees come from the cache");
    add_model_options(*cmd, args->load);
    cmd->callback([args, &context] { throw CLI::RuntimeError(run_info(*args, context)); });
}

}  // namespace csgray::cli
