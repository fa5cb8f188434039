#include "compare/comparison.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

#include "compare/frame_diff.h"
#include "core/render_frame.h"
#include "oracle/oracle.h"
#include "pipeline/save_model.h"

namespace csgray::compare {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Status load(const ComparisonRequest& request, const std::string& path, pipeline::Model& m, double& seconds) {
    auto t0 = Clock::now();
    if (Status st = pipeline::load(path, request.load, m); !st.ok) return st;
    if (request.diagnostics) request.diagnostics(m.diagnostics);
    seconds = since(t0);
    return Status::success();
}

}  // namespace

Status check_request(const ComparisonRequest& request) {
    const bool against = !request.against.empty();
    std::set<std::string> seen;
    for (const std::string& n : request.renderers) {
        if (Status st = pipeline::check_backend_name(n, "--renderers"); !st.ok) return st;
        if (!seen.insert(n).second) return Status::error({}, "--renderers names '" + n + "' twice");
    }
    if (against && request.renderers.size() != 1)
        return Status::error({}, "--against compares two models with one renderer; give --renderers with one name");
    if (!against && request.renderers.size() < 2)
        return Status::error({}, "--renderers needs at least two names (or use --against B with one)");
    return Status::success();
}

namespace {

// Spheres, cones and tori the tracers draw exactly (smooth fidelity, FreeCAD's solids, native
// files): a mesh of them is a tessellation, so meshes are judged with the chord-error tolerance.
RendererTraits traits_of(const pipeline::Backend& backend, const Tree& tree) {
    RendererTraits t;
    t.name = backend.name;
    t.float_precision = !backend.traits.exact;
    t.tessellated = backend.traits.mesh && pipeline::has_curved_primitives(tree);
    t.leaf_ids = backend.traits.leaf_ids;
    return t;
}

Status render_one(const ComparisonRequest& request, const pipeline::Backend& backend, const pipeline::Model& m,
                  const Camera& cam, RendererRun& run) {
    const int w = request.width, h = request.height;
    run.input = m.path;
    run.traits = traits_of(backend, m.tree);
    run.primitives = m.scene.primitives.size();
    run.prepare_note = backend.traits.runs_openscad ? "openscad: parse, CGAL evaluation, STL export, reading the STL; then the Embree BVH"
                       : backend.traits.as_written  ? "nothing to build: the oracle tests every primitive"
                       : backend.traits.mesh        ? "a CGAL evaluation of the tree (or the cached mesh), then the Embree BVH"
                       : backend.traits.needs_gl    ? "a GL context, the shader for the tree's stack depth, the scene's device buffers"
                                                    : "building the renderer (Embree's BVHs)";
    pipeline::BackendOptions options = request.backend;
    Diagnostics backend_diagnostics;
    options.diagnostics = &backend_diagnostics;
    auto t0 = Clock::now();
    std::unique_ptr<Renderer> r;
    Status created = backend.create(m, options, r);
    if (request.diagnostics) request.diagnostics(backend_diagnostics);
    if (!created.ok) return created;
    run.prepare_seconds = since(t0);
    TraceStats stats;
    auto t1 = Clock::now();
    const FlatScene& scene = pipeline::traced_scene(backend, m);
    if (Status st = render_frame(*r, scene, cam, w, h, stats, run.frame, request.look); !st.ok) return st;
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

}  // namespace

Status run_comparison(const ComparisonRequest& request, Report& report) {
    if (Status st = check_request(request); !st.ok) return st;
    const bool against = !request.against.empty();
    const int w = request.width, h = request.height;
    report = Report{};
    report.input = request.input;
    report.against = request.against;
    report.fidelity = openscad::fidelity_name(request.load.fidelity);
    report.width = w;
    report.height = h;
    pipeline::Model ma, mb;
    if (Status st = load(request, request.input, ma, report.load_seconds); !st.ok) return st;
    if (against) {
        double seconds = 0;
        if (Status st = load(request, request.against, mb, seconds); !st.ok) return st;
    }
    report.primitives = ma.scene.primitives.size();
    // One camera for every frame, from the bounds of the tree as written (both models' with
    // --against, so that an edit that grows the model stays in view).
    Box bounds = against ? merge(ma.as_written().bounds, mb.as_written().bounds) : ma.as_written().bounds;
    if (bounds.empty()) return Status::error({request.input}, "the model is empty: nothing to compare");
    report.diagonal = bounds.diagonal();
    if (request.camera) {
        if (Status st = request.camera(bounds, w, h, report.camera); !st.ok) return st;
    } else {
        report.camera = fit_camera(bounds, w, h);
    }

    std::vector<const pipeline::Model*> models{&ma};
    if (against) models.push_back(&mb);
    for (const std::string& name : request.renderers) {
        for (size_t k = 0; k < models.size(); ++k) {
            RendererRun run;
            run.name = against ? name + (k == 0 ? ":A" : ":B") : name;
            Status st = render_one(request, *pipeline::find_backend(name), *models[k], report.camera, run);
            if (!st.ok) {
                if (!request.skip_unavailable || against) return st;
                std::fprintf(stderr, "csgray: skipping renderer %s: %s\n", name.c_str(), st.to_string().c_str());
                report.skipped.push_back(name + ": " + st.to_string());
                break;
            }
            std::fprintf(stderr, "csgray: %-8s %s: prepare %.3f s, trace %.3f s\n", run.name.c_str(), models[k]->path.c_str(),
                         run.prepare_seconds, run.trace_seconds);
            report.renderers.push_back(std::move(run));
        }
    }
    if (report.renderers.size() < 2) return Status::error({request.input}, "fewer than two renderers ran: nothing to compare");

    for (size_t i = 0; i < report.renderers.size(); ++i)
        for (size_t j = i + 1; j < report.renderers.size(); ++j) {
            const RendererRun& ra = report.renderers[i];
            const RendererRun& rb = report.renderers[j];
            PairResult p;
            p.a = i;
            p.b = j;
            p.tolerance = against ? against_tolerance(ra.traits) : tolerance_for(ra.traits, rb.traits);
            DiffOptions o;
            o.camera = report.camera;
            o.diagonal = report.diagonal;
            o.compare_ids = p.tolerance.max_wrong_ids >= 0;
            double t_tol = (ra.traits.float_precision || rb.traits.float_precision) ? 1e-4 : 1e-5;
            o.coincident = [&, t_tol](int px, int py, int32_t ia, int32_t ib, double depth) {
                return coincident_faces(ma.as_written(), report.camera, w, h, px, py, ia, ib, depth, t_tol);
            };
            p.diff = diff_frames(ra.frame, rb.frame, o, p.tolerance);
            report.pairs.push_back(std::move(p));
        }
    return Status::success();
}

}  // namespace csgray::compare
