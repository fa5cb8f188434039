#include "cli/compare_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include <unistd.h>

#include "cli/camera_options.h"
#include "cli/fidelity_option.h"
#include "cli/load_model.h"
#include "cli/renderer_factory.h"
#include "cli/save_model.h"
#include "cli/scad_options.h"
#include "cli/vector_option.h"
#include "compare/frame_diff.h"
#include "compare/openscad_export.h"
#include "compare/report.h"
#include "core/flatten.h"
#include "core/render_frame.h"
#include "gpu_renderer/gpu_renderer.h"
#include "oracle/oracle.h"

namespace csgray::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Exit codes: 0 every pair within tolerance, 1 some pair differs, 2 the comparison could not be
// made (bad input, a renderer that cannot run), as diff(1) does.
constexpr int kDiffer = 1;
constexpr int kTrouble = 2;

// compare defaults to OpenSCAD's own tessellation, so that openscad's mesh is the same solid.
LoadOptions faceted() {
    LoadOptions o;
    o.fidelity = openscad::Fidelity::Faceted;
    return o;
}

struct CompareArgs {
    std::string input, against, renderers, size = "400x300", report = "compare-report";
    LoadOptions load = faceted();  // --openscad, -D, --fidelity; optimize from --no-optimize
    bool no_optimize = false, skip_unavailable = false;
    int threads = 0;
    OpenScadCameraArgs camera;
};

int fail(const Status& st) {
    std::fprintf(stderr, "csgray: %s\n", st.to_string().c_str());
    return kTrouble;
}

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

struct Model {
    std::string path;
    LoadedModel loaded;    // scene: optimized unless --no-optimize (what cpu, gpu, mesh trace)
    FlatScene as_written;  // the tree as written, binarised: what the oracle judges
};

Status load(const CompareArgs& a, const std::string& path, Model& m, double& seconds) {
    auto t0 = Clock::now();
    m.path = path;
    LoadOptions o = a.load;
    o.optimize = !a.no_optimize;
    if (Status st = load_model(path, m.loaded, o); !st.ok) return st;
    for (const Diagnostic& w : m.loaded.warnings) std::fprintf(stderr, "csgray: warning: %s\n", w.to_string().c_str());
    // Without the optimizer the loaded scene already is the tree as written.
    m.as_written = o.optimize ? flatten(m.loaded.tree) : m.loaded.scene;
    seconds = since(t0);
    return Status::success();
}

// Spheres, cones and tori the tracers draw exactly (smooth fidelity, FreeCAD's solids, native
// files): a mesh of them is a tessellation, so meshes are judged with the chord-error tolerance.
compare::RendererTraits traits_of(const std::string& name, const Tree& tree) {
    compare::RendererTraits t;
    t.name = name;
    if (name == "gpu") t.float_precision = true;
    if (name == "mesh" || name == "openscad") t.tessellated = has_curved_primitives(tree);
    if (name == "openscad") t.leaf_ids = false;  // one mesh for the whole model
    return t;
}

// The file openscad evaluates: .scad and .csg as they are, anything else written as .csg first.
Status openscad_input(const Model& m, const fs::path& scratch, std::string& out) {
    std::string ext = lower_extension(m.path);
    if (ext == ".scad" || ext == ".csg") {
        out = m.path;
        return Status::success();
    }
    out = (scratch / (fs::path(m.path).stem().string() + ".csg")).string();
    SaveOptions so;
    so.source_name = m.path;
    return save_model(out, m.loaded.tree, so);
}

Status render_one(const CompareArgs& a, const std::string& renderer, const Model& m, const Camera& cam, int w, int h,
                  const fs::path& scratch, FlatScene& openscad_scene, compare::RendererRun& run) {
    run.input = m.path;
    run.traits = traits_of(renderer, m.loaded.tree);
    RendererOptions options;
    options.threads = a.threads;
    auto t0 = Clock::now();
    const FlatScene* scene = renderer == "oracle" ? &m.as_written : &m.loaded.scene;
    std::string backend = renderer;
    run.primitives = m.loaded.scene.primitives.size();
    if (renderer == "openscad") {
        std::string in;
        if (Status st = openscad_input(m, scratch, in); !st.ok) return st;
        compare::OpenScadExportOptions eo;
        eo.openscad = a.load.scad.openscad;
        eo.defines = a.load.scad.defines;
        TriangleMesh mesh;
        double openscad_seconds = 0;
        if (Status st = compare::openscad_stl_mesh(in, eo, mesh, openscad_seconds); !st.ok) return st;
        openscad_scene = flatten(compare::mesh_tree(std::move(mesh), m.path + " (openscad's STL)"));
        scene = &openscad_scene;
        backend = "cpu";  // the Embree tracer over one mesh leaf
        run.prepare_note = "openscad: parse, CGAL evaluation, STL export, reading the STL; then the Embree BVH";
    } else if (renderer == "oracle") {
        run.prepare_note = "nothing to build: the oracle tests every primitive";
    } else {
        run.prepare_note = "building the renderer (BVHs, device buffers, a CGAL evaluation for mesh)";
    }
    std::unique_ptr<Renderer> r;
    // The mesh renderer evaluates the tree itself (CGAL); openscad's mesh is already evaluated.
    const Tree* tree = renderer == "openscad" ? nullptr : &m.loaded.tree;
    if (Status st = make_renderer(backend, *scene, options, r, tree); !st.ok) return st;
    run.prepare_seconds = since(t0);
    TraceStats stats;
    auto t1 = Clock::now();
    run.frame = render_frame(*r, *scene, cam, w, h, stats);
    run.trace_seconds = since(t1);
    if (auto* gpu = dynamic_cast<const GpuRenderer*>(r.get()); gpu && !gpu->last_error().ok) return gpu->last_error();
    if (stats.aborted > 0)
        std::fprintf(stderr, "csgray: warning: %s: %llu rays hit the iteration bound and show as misses\n",
                     renderer.c_str(), (unsigned long long)stats.aborted);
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

int run_compare(const CompareArgs& a) {
    int w = 0, h = 0;
    if (!parse_size(a.size, w, h)) return fail(Status::error({}, "--size expects WxH (e.g. 400x300), got '" + a.size + "'"));
    if (Status st = openscad_image_size(a.camera, w, h); !st.ok) return fail(st);

    const bool against = !a.against.empty();
    std::vector<std::string> names = split(a.renderers.empty() ? (against ? "cpu" : "cpu,oracle") : a.renderers);
    std::set<std::string> known(renderer_names().begin(), renderer_names().end());
    known.insert("openscad");
    std::set<std::string> seen;
    for (const std::string& n : names) {
        if (!known.count(n)) {
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            return fail(Status::error({}, "--renderers: unknown renderer '" + n + "' (choose from " + list + ")"));
        }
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
    Model ma, mb;
    if (Status st = load(a, a.input, ma, report.load_seconds); !st.ok) return fail(st);
    if (against) {
        double seconds = 0;
        if (Status st = load(a, a.against, mb, seconds); !st.ok) return fail(st);
    }
    report.primitives = ma.loaded.scene.primitives.size();
    // One camera for every frame, from the bounds of the tree as written (both models' with
    // --against, so that an edit that grows the model stays in view).
    Box bounds = against ? merge(ma.as_written.bounds, mb.as_written.bounds) : ma.as_written.bounds;
    if (bounds.empty()) return fail(Status::error({a.input}, "the model is empty: nothing to compare"));
    report.diagonal = bounds.diagonal();
    if (a.camera.any()) {
        if (Status st = openscad_camera(a.camera, bounds, w, h, report.camera); !st.ok) return fail(st);
    } else {
        report.camera = fit_camera(bounds, w, h);
    }

    std::error_code ec;
    fs::path scratch = fs::temp_directory_path() / ("csgray-compare-" + std::to_string(::getpid()));
    fs::create_directories(scratch, ec);
    struct Remove {
        fs::path dir;
        ~Remove() {
            std::error_code e;
            fs::remove_all(dir, e);
        }
    } remove{scratch};

    std::vector<FlatScene> openscad_scenes(2);
    std::vector<const Model*> models{&ma};
    if (against) models.push_back(&mb);
    for (const std::string& name : names) {
        for (size_t k = 0; k < models.size(); ++k) {
            compare::RendererRun run;
            run.name = against ? name + (k == 0 ? ":A" : ":B") : name;
            Status st = render_one(a, name, *models[k], report.camera, w, h, scratch, openscad_scenes[k], run);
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
                return coincident_faces(ma.as_written, report.camera, w, h, px, py, ia, ib, depth, t_tol);
            };
            p.diff = compare::diff_frames(ra.frame, rb.frame, o, p.tolerance);
            report.pairs.push_back(std::move(p));
        }

    if (Status st = compare::write_report(a.report, report); !st.ok) return fail(st);
    std::printf("csgray compare: %s\n", report.summary(a.report).c_str());
    return report.pass() ? 0 : kDiffer;
}

}  // namespace

void add_compare_command(CLI::App& app, const Limits& limits) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Render a model with several renderers (or two versions with one, --against) and compare them per "
                   "pixel; writes DIR/report.json and DIR/index.html; exit 0: agree, 1: differ, 2: error");
    cmd->add_option("input", args->input, "Model file (.scad, .csg, .csgb, .json)")->required()->check(CLI::ExistingFile);
    std::string names;
    for (const std::string& n : renderer_names()) names += n + ", ";
    cmd->add_option("--renderers", args->renderers,
                    "Comma-separated: " + names + "openscad (OpenSCAD's own STL export, ray-cast); default cpu,oracle, "
                    "or cpu with --against");
    cmd->add_option("--against", args->against, "A second version of the model: compare INPUT and it with one renderer")
        ->check(CLI::ExistingFile);
    cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
    add_openscad_camera_options(*cmd, args->camera);
    cmd->add_option("--report", args->report, "Folder for report.json, index.html and the images")->capture_default_str();
    add_fidelity_option(*cmd, args->load.fidelity,
                        "For .csg/.scad input: faceted (default here: OpenSCAD's own polygons, the solid every renderer "
                        "including openscad traces) or smooth (exact spheres and cones; looser tolerances against meshes)");
    cmd->add_flag("--no-optimize", args->no_optimize, "cpu, gpu and mesh trace the tree as written (the oracle always does)");
    cmd->add_flag("--skip-unavailable", args->skip_unavailable,
                  "Leave out a renderer that cannot run here (no GL context, no openscad) instead of failing");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
    // Also what the openscad renderer runs, with the same -D values.
    add_scad_options(*cmd, args->load.scad.openscad, args->load.scad.defines);
    cmd->callback([args, &limits] {
        args->load.limits = limits;
        throw CLI::RuntimeError(run_compare(*args));
    });
}

}  // namespace csgray::cli
