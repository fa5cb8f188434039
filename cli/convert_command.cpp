#include "cli/convert_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/fidelity_option.h"
#include "cli/load_model.h"
#include "cli/save_model.h"
#include "cli/scad_options.h"
#include "cli/vector_option.h"
#include "cli/verified_save.h"

namespace csgray::cli {

namespace {

struct ConvertArgs {
    Limits limits;  // the --max-* flags
    std::string input, output, size = "800x600", format;
    bool force = false;
    bool verify = false;
    std::string freecadcmd;  // --verify of .FCStd output
    int verify_timeout = 300;
    openscad::Fidelity fidelity = openscad::Fidelity::Smooth;  // .csg and .scad input
    std::string openscad;              // .scad input only
    std::vector<std::string> defines;  // .scad input only: -D name=value
};

int fail(const Status& st) {
    std::fprintf(stderr, "csgray: %s\n", st.to_string().c_str());
    return 1;
}

int run_convert(const ConvertArgs& a) {
    namespace fs = std::filesystem;
    SaveOptions save;
    if (!parse_size(a.size, save.width, save.height))
        return fail(Status::error({}, "--size expects WxH (e.g. 1280x720), got '" + a.size + "'"));
    std::error_code ec;
    // Compared as files, not names: "./a.csg" and "a.csg", or a link to it, are the input too.
    if (fs::exists(a.output, ec)) {
        if (fs::equivalent(a.input, a.output, ec))
            return fail(Status::error({a.output}, "output is the input file; convert never overwrites its input"));
        if (!a.force) return fail(Status::error({a.output}, "output exists; pass --force to replace it"));
    }
    if (Status st = check_save_format(a.output, a.format); !st.ok) return fail(st);
    if (a.verify)
        if (Status st = check_verifiable(a.output, a.format); !st.ok) return fail(st);
    save.format = a.format;

    Tree tree;
    Diagnostics warnings;
    openscad::ScadOptions scad;
    scad.openscad = a.openscad;
    scad.defines = a.defines;
    if (Status st = load_tree(a.input, tree, &warnings, a.limits, scad, a.fidelity); !st.ok) return fail(st);
    for (const Diagnostic& warning : warnings) std::fprintf(stderr, "csgray: warning: %s\n", warning.to_string().c_str());
    save.source_name = a.input;
    warnings.clear();
    std::string verified;
    Status st;
    if (a.verify) {
        VerifyOptions v;
        v.freecadcmd = a.freecadcmd;
        v.openscad = a.openscad;
        v.timeout_seconds = a.verify_timeout;
        st = save_verified(a.output, tree, save, v, &warnings, verified);
    } else {
        st = save_model(a.output, tree, save, &warnings);
    }
    for (const Diagnostic& warning : warnings) std::fprintf(stderr, "csgray: warning: %s\n", warning.to_string().c_str());
    if (!st.ok) return fail(st);
    if (!verified.empty()) std::printf("%s: verified: %s\n", a.output.c_str(), verified.c_str());
    return 0;
}

}  // namespace

void add_convert_command(CLI::App& app, const Limits& limits) {
    auto args = std::make_shared<ConvertArgs>();
    CLI::App* cmd = app.add_subcommand("convert", "Convert a model between .scad/.csg, .FCStd, .csgb and .json (also to .pov)");
    cmd->add_option("input", args->input, "Model file (.scad, .csg, .FCStd, .csgb, .json)")->required()->check(CLI::ExistingFile);
    cmd->add_option("output", args->output, "Output file (.csg, .scad, .FCStd, .csgb, .json, .pov)")->required();
    cmd->add_option("--to", args->format, "Output format regardless of OUT's extension (csg, scad, fcstd, csgb, json, pov)");
    cmd->add_flag("--force", args->force, "Replace an existing output file (never the input)");
    cmd->add_flag("--verify", args->verify,
                  "Before the output appears, open it in the program that reads it (freecadcmd for .FCStd: recompute, "
                  "every shape valid; openscad for .csg/.scad) and keep it only if that program accepts it");
    cmd->add_option("--freecadcmd", args->freecadcmd, "The freecadcmd program for --verify (default: freecadcmd on PATH)");
    cmd->add_option("--verify-timeout", args->verify_timeout, "Seconds the checking program may take before it is stopped")
        ->capture_default_str()
        ->check(CLI::Range(1, 86400));
    add_fidelity_option(*cmd, args->fidelity);
    add_scad_options(*cmd, args->openscad, args->defines);
    cmd->add_option("--size", args->size, "Image size WxH the .pov camera is fitted for")->capture_default_str();
    cmd->callback([args, &limits] {
        args->limits = limits;
        throw CLI::RuntimeError(run_convert(*args));
    });
}

}  // namespace csgray::cli
