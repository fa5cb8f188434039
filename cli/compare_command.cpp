#include "cli/compare_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>


#include "cli/camera_options.h"
#include "cli/command_support.h"
#include "cli/vector_option.h"
#include "compare/frame_diff.h"
#include "compare/report.h"
#include "core/render_frame.h"
#include "oracle/oracle.h"
#include "pipeline/backends.h"
#include "pipeline/save_model.h"

namespace csgray::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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
};

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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

Status load(const CompareArgs& a, const CliContext& context, const std::string& path, pipeline::Model& m,
            double& seconds) {
    auto t0 = Clock::now();
    pipeline::LoadOptions o = a.load;
    o.limits = context.limits;
    o.optimize = !a.no_optimize;
    if (Status st = pipeline::load(path, o, m); !st.ok) return st;
    print_diagnostics(m.diagnostics);
    seconds = since(t0);
    return Status::success();
}

// Spheres, cones and tori the tracers draw exactly (smooth fidelity, FreeCAD's solids, native
// files): a mesh of them is a tessellation, so meshes are judged with the chord-error tolerance.
compare::RendererTraits traits_of(const pipeline::Backend& backend, const Tree& tree) {
    compare::RendererTraits t;
    t.name = backend.name;
    t.float_precision = !backend.traits.exact;
    t.tessellated = backend.traits.mesh && pipeline::has_curved_primitives(tree);
    t.leaf_ids = backend.traits.leaf_ids;
    return t;
}

Status render_one(const CompareArgs& a, const pipeline::Backend& backend, const pipeline::Model& m, const Camera& cam,
                  int w, int h, compare::RendererRun& run) {
    run.input = m.path;
    run.traits = traits_of(backend, m.tree);
    run.primitives = m.scene.primitives.size();
    run.prepare_note = backend.traits.runs_openscad ? "openscad: parse, CGAL evaluation, STL export, reading the STL; then the Embree BVH"
                       : backend.traits.as_written  ? "nothing to build: the oracle tests every primitive"
                       : backend.traits.mesh        ? "a CGAL evaluation of the tree (or the cached mesh), then the Embree BVH"
                                                    : "building the renderer (BVHs, device buffers)";
    pipeline::BackendOptions options;
    options.renderer.threads = a.threads;
    options.openscad = a.load.openscad;
    auto t0 = Clock::now();
    std::unique_ptr<Renderer> r;
    if (Status st = backend.create(m, options, r); !st.ok) return st;
    run.prepare_seconds = since(t0);
    TraceStats stats;
    auto t1 = Clock::now();
    const FlatScene& scene = backend.traits.as_written ? m.as_written() : m.scene;
    if (Status st = render_frame(*r, scene, cam, w, h, stats, run.frame); !st.ok) return st;
    run.trace_seconds = since(t1);
    if (stats.aborted > 0)
        std::fprintf(stderr, "csgray: warning: %s: %llu rays hit the iteration bound and show as misses\n",
                     backend.name.c_str(), (unsigned long long)stats.aborted);
    return Status::success();
}

// Whether leaves `ia` and `ib` both have a surface at `depth` on the pixel's ray: coincident
// faces, where either id is right (OpenSCAD models are full of them).
bool coincident_faces(const FlatScene& scene, const Camera& cam, int w, int h, int px, int py, int32_t ia, int32_t ib,
                      double depth, double tolerance) {
    Ray ray = cam.primary_ray(px, py, w, h);
    bool a = false, b = false;
    for (const Crossing& c : oracle_crossings(scene, ray)) {
        if (std::fabs(c.t - depth) > tolerance * std::max(1.0, depth)) continue;
        int32_t id = int32_t(scene.primitives[c.primitive].info.y);
        a |= id == ia;
        b |= id == ib;
    }
    return a && b;
}

int run_compare(const CompareArgs& a, const CliContext& context) {
    int w = 0, h = 0;
    if (!parse_size(a.size, w, h)) return fail(Status::error({}, "--size expects WxH (e.g. 400x300), got '" + a.size + "'"));
    if (Status st = openscad_image_size(a.camera, w, h); !st.ok) return fail(st);

    const bool against = !a.against.empty();
    std::vector<std::string> names = split(a.renderers.empty() ? (against ? "cpu" : "cpu,oracle") : a.renderers);
    std::set<std::string> seen;
    for (const std::string& n : names) {
        if (Status st = pipeline::check_backend_name(n, "--renderers"); !st.ok) return fail(st);
        if (!seen.insert(n).second) return fail(Status::error({}, "--renderers names '" + n + "' twice"));
    }
    if (against && names.size() != 1)
        return fail(Status::error({}, "--against compares two models with one renderer; give --renderers with one name"));
    if (!against && names.size() < 2)
        return fail(Status::error({}, "--renderers needs at least two names (or use --against B with one)"));

    compare::Report report;
    report.input = a.input;
    report.against = a.against;
    report.fidelity = a.load.fidelity == openscad::Fidelity::Faceted ? "faceted" : "smooth";
    report.width = w;
    report.height = h;
    pipeline::Model ma, mb;
    if (Status st = load(a, context, a.input, ma, report.load_seconds); !st.ok) return fail(st);
    if (against) {
        double seconds = 0;
        if (Status st = load(a, context, a.against, mb, seconds); !st.ok) return fail(st);
    }
    report.primitives = ma.scene.primitives.size();
    // One camera for every frame, from the bounds of the tree as written (both models' with
    // --against, so that an edit that grows the model stays in view).
    Box bounds = against ? merge(ma.as_written().bounds, mb.as_written().bounds) : ma.as_written().bounds;
    if (bounds.empty()) return fail(Status::error({a.input}, "the model is empty: nothing to compare"));
    report.diagonal = bounds.diagonal();
    if (a.camera.any()) {
        if (Status st = openscad_camera(a.camera, bounds, w, h, report.camera); !st.ok) return fail(st);
    } else {
        report.camera = fit_camera(bounds, w, h);
    }

    std::vector<const pipeline::Model*> models{&ma};
    if (against) models.push_back(&mb);
    for (const std::string& name : names) {
        for (size_t k = 0; k < models.size(); ++k) {
            compare::RendererRun run;
            run.name = against ? name + (k == 0 ? ":A" : ":B") : name;
            Status st = render_one(a, *pipeline::find_backend(name), *models[k], report.camera, w, h, run);
            if (!st.ok) {
                if (!a.skip_unavailable || against) return fail(st);
                std::fprintf(stderr, "csgray: skipping renderer %s: %s\n", name.c_str(), st.to_string().c_str());
                report.skipped.push_back(name + ": " + st.to_string());
                break;
            }
            std::fprintf(stderr, "csgray: %-8s %s: prepare %.3f s, trace %.3f s\n", run.name.c_str(), models[k]->path.c_str(),
                         run.prepare_seconds, run.trace_seconds);
            report.renderers.push_back(std::move(run));
        }
    }
    if (report.renderers.size() < 2) return fail(Status::error({a.input}, "fewer than two renderers ran: nothing to compare"));

    for (size_t i = 0; i < report.renderers.size(); ++i)
        for (size_t j = i + 1; j < report.renderers.size(); ++j) {
            const compare::RendererRun& ra = report.renderers[i];
            const compare::RendererRun& rb = report.renderers[j];
            compare::PairResult p;
            p.a = i;
            p.b = j;
            p.tolerance = against ? compare::against_tolerance(ra.traits) : compare::tolerance_for(ra.traits, rb.traits);
            compare::DiffOptions o;
            o.camera = report.camera;
            o.diagonal = report.diagonal;
            o.compare_ids = p.tolerance.max_wrong_ids >= 0;
            double t_tol = (ra.traits.float_precision || rb.traits.float_precision) ? 1e-4 : 1e-5;
            o.coincident = [&, t_tol](int px, int py, int32_t ia, int32_t ib, double depth) {
                return coincident_faces(ma.as_written(), report.camera, w, h, px, py, ia, ib, depth, t_tol);
            };
            p.diff = compare::diff_frames(ra.frame, rb.frame, o, p.tolerance);
            report.pairs.push_back(std::move(p));
        }

    if (Status st = compare::write_report(a.report, report); !st.ok) return fail(st);
    std::printf("csgray compare: %s\n", report.summary(a.report).c_str());
    return report.pass() ? kExitOk : kExitDiffer;
}

}  // namespace

void add_compare_command(CLI::App& app, const CliContext& context) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Render a model with several renderers (or two versions with one, --against) and compare them per "
                   "pixel; writes DIR/report.json and DIR/index.html; exit 0: agree, 1: differ, 2: error");
    cmd->add_option("input", args->input, model_argument_help(true))->required();
    cmd->add_option("--renderers", args->renderers,
                    "Comma-separated renderers (" + backends_help() + "); default cpu,oracle, or cpu with --against");
    cmd->add_option("--against", args->against, "A second version of the model: compare INPUT and it with one renderer");
    cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
    add_openscad_camera_options(*cmd, args->camera);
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
