#include "ground_truth/ground_truth.h"
#include "cli/command_support.h"

#include <cstdio>

#include "pipeline/backends.h"
#include "pipeline/input_formats.h"
#include "pipeline/names.h"
#include "pipeline/paper_scenes.h"

namespace csgray::cli {

const std::vector<ExitCodeRow>& exit_code_table() {
    static const std::vector<ExitCodeRow> table{
        {kExitOk, "success (compare: every pair of renders agrees)"},
        {kExitDiffer, "compare: some pair of renders differs beyond its tolerance"},
        {kExitFailure, "the work could not be done: unreadable or malformed input, a limit exceeded, a renderer "
                       "that cannot run here, an output that could not be written"},
        {kExitUsage, "the command line is wrong: unknown command or flag, a bad value, a missing argument"},
    };
    return table;
}

int fail(const Status& st) {
    std::fprintf(stderr, "csgray: %s\n", st.to_string().c_str());
    return kExitFailure;
}

int usage_error(const Status& st) {
    std::fprintf(stderr, "csgray: %s\n", st.to_string().c_str());
    return kExitUsage;
}

void print_diagnostics(const Diagnostics& diagnostics) {
    for (const Diagnostic& d : diagnostics)
        std::fprintf(stderr, "csgray: %s: %s\n", d.severity == Diagnostic::Severity::Note ? "note" : "warning",
                     d.to_string().c_str());
}

void add_limits_options(CLI::App& app, Limits& limits) {
    // Inherited by every subcommand added later: their unknown flags are tried on `app`.
    app.fallthrough();
    auto add = [&](const char* name, uint64_t& value, const char* what) {
        app.add_option(name, value, what)->check(CLI::Range(uint64_t(1), UINT64_MAX))->capture_default_str()->group("Limits");
    };
    add("--max-file-bytes", limits.file_bytes, "Largest input file read, in bytes");
    add("--max-nodes", limits.nodes, "Most tree nodes (operations and primitives) in one model");
    add("--max-depth", limits.depth, "Deepest nesting of operations in one model");
    add("--max-zip-entry-bytes", limits.zip_entry_bytes, "Largest uncompressed entry read from a .FCStd zip");
    add("--max-zip-total-bytes", limits.zip_total_bytes, "Most uncompressed bytes read from one .FCStd zip");
    add("--max-triangles", limits.mesh_triangles, "Most triangles in one mesh or tessellation");
}

CLI::Validator one_of(const std::vector<std::string>& choices) {
    const std::string list = pipeline::joined(choices);
    CLI::Validator v(
        [choices, list](std::string& value) -> std::string {
            for (const std::string& c : choices)
                if (c == value) return {};
            return "'" + value + "' is not one of: " + list;
        },
        "one of: " + list);
    return v;
}

void add_model_options(CLI::App& cmd, pipeline::LoadOptions& load, const std::string& fidelity_help) {
    auto fidelity = std::make_shared<std::string>(openscad::fidelity_name(load.fidelity));
    cmd.add_option("--fidelity", *fidelity,
                   !fidelity_help.empty() ? fidelity_help
                                          : "For .csg/.scad input: smooth (exact spheres and cones) or faceted (OpenSCAD's "
                                            "own tessellation from $fn/$fa/$fs, as convex polyhedra)")
        ->check(one_of({"smooth", "faceted"}))
        ->capture_default_str()
        ->each([&load, fidelity](const std::string& v) { (void)openscad::parse_fidelity(v, load.fidelity); });
    cmd.add_option("--openscad", load.openscad.openscad, "The openscad program for .scad input (default: openscad on PATH)");
    // One value per -D (repeat the flag for more), so `-D a=1 model.scad` keeps the positional.
    cmd.add_option("-D", load.openscad.defines, "For .scad input: set a variable, name=value (passed to openscad as -D)")
        ->allow_extra_args(false);
    cmd.add_option_function<int>(
           "--openscad-timeout",
           [&load](const int& seconds) {
               load.openscad.timeout_seconds = seconds;
               load.openscad.timeout_chosen = true;
           },
           "Seconds each openscad run may take before it is stopped: the .scad export, each subtree openscad "
           "evaluates, the openscad renderer's CGAL render (default: " +
               std::to_string(openscad::OpenScadProgram{}.timeout_seconds) + " s, the renderer " +
               std::to_string(openscad::kRenderTimeoutSeconds) + " s)")
        ->check(CLI::Range(1, 86400));
    load.subtree_cache_dir = ground_truth::default_cache_dir() + "/subtrees";
    load.brep_cache_dir = ground_truth::default_cache_dir() + "/breps";
    cmd.add_flag_callback("--no-cache", [&load] { load.subtree_cache_dir.clear(), load.brep_cache_dir.clear(), ground_truth::disable_mesh_cache(); },
                          "For .csg/.scad input: evaluate every subtree again; for .FCStd input: tessellate every "
                          "stored shape again; for a CGAL mesh (convert to .stl/.off/.obj/.ply/.vtp, the mesh "
                          "renderer): evaluate it again; instead of reading what an earlier run kept in the cache "
                          "($CSGRAY_CACHE_DIR, else $XDG_CACHE_HOME/csgray, else ~/.cache/csgray)");
}

std::string model_argument_help(bool paper_scenes) {
    std::string s = "Model file (" + pipeline::input_extensions_text() + ")";
    if (paper_scenes) s += ", or one of the paper's scenes generated in memory (" + pipeline::paper_scene_names_text() + ")";
    return s;
}

std::string backends_help() {
    std::vector<std::string> entries;
    for (const pipeline::Backend& b : pipeline::backends()) entries.push_back(b.name + ": " + b.summary);
    return pipeline::joined(entries, "; ");
}

void add_renderer_option(CLI::App& cmd, std::string& name, const std::string& help_lead) {
    std::vector<std::string> names;
    for (const pipeline::Backend& b : pipeline::backends()) names.push_back(b.name);
    cmd.add_option("--renderer", name, help_lead + " (" + backends_help() + ")")->capture_default_str()->check(one_of(names));
}

}  // namespace csgray::cli
