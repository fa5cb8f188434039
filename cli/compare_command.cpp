#include "cli/compare_command.h"

#include <cstdio>
#include <memory>

#include "cli/camera_options.h"
#include "cli/command_support.h"
#include "cli/look_options.h"
#include "cli/vector_option.h"
#include "compare/comparison.h"
#include "compare/report.h"
#include "pipeline/backends.h"

namespace csgray::cli {

namespace {

// compare defaults to OpenSCAD's own tessellation, so that openscad's mesh is the same solid.
pipeline::LoadOptions faceted() {
    pipeline::LoadOptions o;
    o.fidelity = openscad::Fidelity::Faceted;
    return o;
}

struct CompareArgs {
    std::string input, against, renderers, size = "400x300", report = "compare-report";
    pipeline::LoadOptions load = faceted();  // --openscad, -D, --fidelity; optimize from --no-optimize
    bool no_optimize = false, skip_unavailable = false;
    int threads = 0;
    OpenScadCameraArgs camera;
    LookArgs look;
};

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= s.size()) {
        size_t comma = s.find(',', start);
        std::string part = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (!part.empty()) out.push_back(part);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

int run_compare(const CompareArgs& a, const CliContext& context) {
    compare::ComparisonRequest request;
    if (Status st = parse_size_option("--size", a.size, request.width, request.height, "400x300"); !st.ok) return usage_error(st);
    if (Status st = openscad_image_size(a.camera, request.width, request.height); !st.ok) return usage_error(st);
    request.input = a.input;
    request.against = a.against;
    request.renderers = split(a.renderers.empty() ? (a.against.empty() ? "cpu,oracle" : "cpu") : a.renderers);
    request.load = a.load;
    request.load.limits = context.limits;
    request.load.optimize = !a.no_optimize;
    request.backend.renderer.threads = a.threads;
    request.backend.openscad = a.load.openscad;
    request.skip_unavailable = a.skip_unavailable;
    if (Status st = resolve_look(a.look, a.input, request.look); !st.ok) return usage_error(st);
    request.diagnostics = print_diagnostics;
    if (a.camera.any())
        request.camera = [camera = a.camera](const Box& bounds, int w, int h, Camera& out) {
            return openscad_camera(camera, bounds, w, h, out);
        };
    if (Status st = compare::check_request(request); !st.ok) return usage_error(st);
    compare::Report report;
    if (Status st = compare::run_comparison(request, report); !st.ok) return fail(st);
    if (Status st = compare::write_report(a.report, report); !st.ok) return fail(st);
    std::printf("csgray compare: %s\n", report.summary(a.report).c_str());
    return report.pass() ? kExitOk : kExitDiffer;
}

}  // namespace

void add_compare_command(CLI::App& app, const CliContext& context) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Render a model with several renderers (or two versions with one, --against) and compare them per "
                   "pixel; writes DIR/report.json and DIR/index.html; exit 0: agree, 1: differ (csgray --help lists every exit code)");
    cmd->add_option("input", args->input, model_argument_help(true))->required();
    cmd->add_option("--renderers", args->renderers,
                    "Comma-separated renderers (" + backends_help() + "); default cpu,oracle, or cpu with --against");
    cmd->add_option("--against", args->against, "A second version of the model: compare INPUT and it with one renderer");
    cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
    add_openscad_camera_options(*cmd, args->camera);
    add_look_options(*cmd, args->look);
    cmd->add_option("--report", args->report, "Folder for report.json, index.html and the images")->capture_default_str();
    add_model_options(*cmd, args->load,
                      "For .csg/.scad input: faceted (default here: OpenSCAD's own polygons, the solid every renderer "
                        "including openscad traces) or smooth (exact spheres and cones; looser tolerances against meshes)");
    cmd->add_flag("--no-optimize", args->no_optimize, "cpu, gpu and mesh trace the tree as written (the oracle always does)");
    cmd->add_flag("--skip-unavailable", args->skip_unavailable,
                  "Leave out a renderer that cannot run here (no GL context, no openscad) instead of failing");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd->callback([args, &context] { throw CLI::RuntimeError(run_compare(*args, context)); });
}

}  // namespace csgray::cli
