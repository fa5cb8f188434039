#include "cli/convert_command.h"

#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "cli/vector_option.h"
#include "pipeline/input_formats.h"
#include "pipeline/model.h"
#include "pipeline/save_model.h"
#include "pipeline/verified_save.h"

namespace csgray::cli {

namespace {

struct ConvertArgs {
    std::string input, output, size = "800x600", format;
    bool force = false;
    bool verify = false;
    std::string freecadcmd;  // --verify of .FCStd output
    int verify_timeout = 300;
    pipeline::LoadOptions load;  // --fidelity; .scad input: --openscad, -D
};

int run_convert(const ConvertArgs& a, const CliContext& context) {
    using pipeline::SaveOptions;
    SaveOptions save;
    if (Status st = parse_size_option("--size", a.size, save.width, save.height); !st.ok) return usage_error(st);
    if (Status st = pipeline::check_save_format(a.output, a.format); !st.ok) return usage_error(st);
    if (a.verify)
        if (Status st = pipeline::check_verifiable(a.output, a.format); !st.ok) return usage_error(st);
    save.format = a.format;
    // The output rule (core/output_target.h), checked before any work and again as the file
    // appears: never the input (compared as files), no replacing without --force.
    save.output.force = a.force;
    save.output.inputs = {a.input};
    if (Status st = pipeline::check_save_target(a.output, save); !st.ok) return fail(st);

    Tree tree;
    pipeline::LoadOptions load = a.load;
    load.limits = context.limits;
    Diagnostics read_diagnostics;
    if (Status st = pipeline::load_tree(a.input, load, tree, read_diagnostics); !st.ok) return fail(st);
    print_diagnostics(read_diagnostics);
    save.source_name = a.input;
    save.limits = load.limits;
    Diagnostics warnings;
    std::string verified;
    Status st;
    if (a.verify) {
        pipeline::VerifyOptions v;
        v.freecadcmd = a.freecadcmd;
        v.openscad = a.load.openscad.openscad;
        v.timeout_seconds = a.verify_timeout;
        st = pipeline::save_verified(a.output, tree, save, v, &warnings, verified);
    } else {
        st = pipeline::save_model(a.output, tree, save, &warnings);
    }
    print_diagnostics(warnings);
    if (!st.ok) return fail(st);
    // With the model on standard output, the verdict goes beside the messages instead.
    if (!verified.empty())
        std::fprintf(is_stdout_path(a.output) ? stderr : stdout, "%s: verified: %s\n",
                     is_stdout_path(a.output) ? "standard output" : a.output.c_str(), verified.c_str());
    return kExitOk;
}

}  // namespace

void add_convert_command(CLI::App& app, const CliContext& context) {
    auto args = std::make_shared<ConvertArgs>();
    CLI::App* cmd = app.add_subcommand("convert", "Convert a model from any input format (" + pipeline::input_extensions_text() +
                                                      ") to any output format (" + pipeline::save_extensions_text() + ")");
    cmd->add_option("input", args->input, model_argument_help(false))->required();
    cmd->add_option("output", args->output,
                    "Output file (" + pipeline::save_extensions_text() + "), or - for standard output with --to and a text format")
        ->required();
    cmd->add_option("--to", args->format,
                    "Output format regardless of OUT's extension (" + pipeline::save_formats_help() + ")");
    cmd->add_flag("--force", args->force, kForceHelp);
    cmd->add_flag("--verify", args->verify,
                  "Before the output appears, open it in the program that reads it (freecadcmd for .FCStd: recompute, "
                  "every shape valid; openscad for .csg/.scad) and keep it only if that program accepts it");
    cmd->add_option("--freecadcmd", args->freecadcmd, "The freecadcmd program for --verify (default: freecadcmd on PATH)");
    cmd->add_option("--verify-timeout", args->verify_timeout, "Seconds the checking program may take before it is stopped")
        ->capture_default_str()
        ->check(CLI::Range(1, 86400));
    add_model_options(*cmd, args->load);
    cmd->add_option("--size", args->size, "Image size WxH the .pov camera is fitted for")->capture_default_str();
    cmd->callback([args, &context] { throw CLI::RuntimeError(run_convert(*args, context)); });
}

}  // namespace csgray::cli
