#include "cli/info_command.h"

#include <cstdio>
#include <memory>

#include "cli/fidelity_option.h"
#include "cli/load_model.h"
#include "cli/scad_options.h"
#include "core/flatten.h"
#include "optimizer/optimize.h"

namespace csgray::cli {

namespace {

struct InfoArgs {
    std::string input;
    bool no_optimize = false;
    bool type1_only = false;
    LoadOptions load;  // --openscad, -D, --fidelity; the optimizer runs here, not in the loader
};

void print_row(const char* label, const FlatScene& s, double seconds) {
    std::printf("%-10s %12zu %12zu %8u %12.2f %12u", label, s.primitives.size(), s.nodes.size(), s.height,
                optimizer::sah_cost(s), s.stack_bound);
    if (seconds >= 0) std::printf(" %12.3f", seconds);
    std::printf("\n");
}

int run_info(const InfoArgs& a) {
    LoadedModel model;
    LoadOptions options = a.load;
    options.optimize = false;
    if (Status st = load_model(a.input, model, options); !st.ok) {
        std::fprintf(stderr, "csgray: %s\n", st.to_string().c_str());
        return 1;
    }
    for (const Diagnostic& w : model.warnings) std::fprintf(stderr, "csgray: warning: %s\n", w.to_string().c_str());
    std::printf("%s\n", a.input.c_str());
    std::printf("%-10s %12s %12s %8s %12s %12s %12s\n", "tree", "primitives", "nodes", "height", "SAH cost",
                "stack bound", "optimize s");
    print_row("input", model.scene, -1);
    if (!a.no_optimize) {
        optimizer::OptimizeReport report;
        optimizer::OptimizeOptions optimize_options;
        optimize_options.type2_rotations = !a.type1_only;
        FlatScene optimized = optimizer::optimize(model.tree, &report, {}, optimize_options);
        print_row("optimized", optimized, report.seconds);
        std::printf("rotations: %llu (type 2: %llu)\n", (unsigned long long)report.rotations,
                    (unsigned long long)report.rotations_type2);
        if (report.fell_back) std::printf("optimizer fell back to the unoptimized tree: %s\n", report.why.c_str());
    }
    return 0;
}

}  // namespace

void add_info_command(CLI::App& app, const Limits& limits) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* cmd = app.add_subcommand(
        "info", "Print primitives, nodes, height, SAH cost, stack bound and optimize time, before and after");
    cmd->add_option("input", args->input, "Model file")->required()->check(CLI::ExistingFile);
    cmd->add_flag("--no-optimize", args->no_optimize, "Only describe the tree as written");
    cmd->add_flag("--type1-only", args->type1_only,
                  "Lower the height with associative (type 1) rotations only, to compare with the default, which "
                  "adds type 2 (docs/optimizer.md)");
    add_fidelity_option(*cmd, args->load.fidelity);
    add_scad_options(*cmd, args->load.scad.openscad, args->load.scad.defines);
    cmd->callback([args, &limits] {
        args->load.limits = limits;
        throw CLI::RuntimeError(run_info(*args));
    });
}

}  // namespace csgray::cli
