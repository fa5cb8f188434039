#include "cli/render_command.h"

#include <cstdio>
#include <memory>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "cli/camera_options.h"
#include "cli/command_support.h"
#include "cli/look_options.h"
#include "cli/vector_option.h"
#include "core/camera.h"
#include "core/frame_io.h"
#include "core/output_target.h"
#include "core/render_frame.h"
#include "pipeline/backends.h"
#include "pipeline/overlay_passes.h"
#include "pipeline/save_model.h"

namespace csgray::cli {

namespace {

struct RenderArgs {
    std::string input, output, renderer = "cpu", size = "800x600";
    std::string eye, target, up = "0,0,1";
    double fov = 22.5;
    std::string depth, normals, ids;
    bool stats = false;
    bool force = false;
    bool no_optimize = false, optimize = false;
    int threads = 0;
    uint32_t max_iterations = 0;
    pipeline::LoadOptions load;  // --openscad, -D, --fidelity (bound directly); optimize from --no-optimize
    OpenScadCameraArgs openscad_camera;  // --camera, --imgsize, --viewall, ... as openscad takes them
    std::string view;                    // --view=axes,scales as openscad takes it
    LookArgs look;                       // --colorscheme, --render, --preview
};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// render writes PNG only; a name that asks for anything else (openscad's -o x.stl, a .jpg) would
// otherwise get a PNG under a misleading name. A name without an extension is written as PNG.
Status check_image_output(const std::string& path) {
    if (path.empty() || path == "-") return Status::success();
    std::string ext = lower(std::filesystem::path(path).extension().string());
    if (ext.empty() || ext == ".png") return Status::success();
    for (const pipeline::OutputFormat& f : pipeline::output_formats())
        if (lower(f.extension) == ext)
            return Status::error({path}, "render writes PNG images only; for a " + f.extension +
                                             " file use 'csgray convert INPUT " + path + "'");
    return Status::error({path}, "render cannot write " + ext + " images; it writes PNG (-o NAME.png, or - for standard output)");
}

Status make_camera(const RenderArgs& a, const FlatScene& scene, int w, int h, Camera& cam) {
    // --projection alone also goes with csgray's own --eye/--target.
    const OpenScadCameraArgs& o = a.openscad_camera;
    const bool own_camera = !a.eye.empty() || !a.target.empty();
    if (o.framing() || (!o.projection.empty() && !own_camera)) {
        if (own_camera)
            return Status::error({}, "give either OpenSCAD's --camera flags or --eye/--target, not both");
        return openscad_camera(a.openscad_camera, scene.bounds, w, h, cam);
    }
    cam = fit_camera(scene.bounds, w, h, a.fov);
    if (!a.eye.empty() || !a.target.empty()) {
        if (!a.eye.empty()) {
            auto eye = parse_vec3(a.eye);
            if (!eye) return Status::error({}, "--eye expects X,Y,Z, got '" + a.eye + "'");
            cam.eye = *eye;
        }
        if (!a.target.empty()) {
            auto target = parse_vec3(a.target);
            if (!target) return Status::error({}, "--target expects X,Y,Z, got '" + a.target + "'");
            cam.target = *target;
        }
    }
    auto up = parse_vec3(a.up);
    if (!up) return Status::error({}, "--up expects X,Y,Z, got '" + a.up + "'");
    cam.up = *up;
    cam.fov_degrees = a.fov;
    if (!o.projection.empty() && !parse_projection(o.projection, cam.projection))
        return Status::error({}, "--projection expects 'o' or 'p' (ortho or perspective), got '" + o.projection + "'");
    return cam.validate();
}

int run_render(const RenderArgs& a, const CliContext& context) {
    int w = 0, h = 0;
    if (Status st = parse_size_option("--size", a.size, w, h); !st.ok) return usage_error(st);
    if (Status st = openscad_image_size(a.openscad_camera, w, h); !st.ok) return usage_error(st);
    Look look;
    if (Status st = resolve_look(a.look, a.input, look); !st.ok) return usage_error(st);
    if (a.output.empty() && a.depth.empty() && a.normals.empty() && a.ids.empty() && !a.stats)
        return usage_error(Status::error({}, "nothing to write: give -o OUT.png, --depth, --normals, --ids or --stats"));
    const pipeline::Backend* backend = pipeline::find_backend(a.renderer);
    if (!backend) return usage_error(pipeline::check_backend_name(a.renderer, "--renderer"));
    // Camera flags are checked before any model is read (an unreadable one is the command line's fault).
    FlatScene unit;
    unit.bounds = kUnitBox;
    Camera probe;
    if (Status st = make_camera(a, unit, w, h, probe); !st.ok) return usage_error(st);
    AxesStyle axes;
    std::vector<std::string> view_warnings;
    if (Status st = openscad_view(a.view, axes, view_warnings); !st.ok) return usage_error(st);
    axes.color = look.axes;
    for (const std::string& warning : view_warnings) std::fprintf(stderr, "csgray: warning: %s\n", warning.c_str());
    // Every output under the one rule (core/output_target.h), checked before the model is read:
    // never the input, no replacing without --force, no two outputs the same file.
    OutputRule rule;
    rule.force = a.force;
    rule.inputs = {a.input};
    std::vector<std::string> outputs;
    for (const std::string* o : {&a.output, &a.depth, &a.normals, &a.ids})
        if (!o->empty()) outputs.push_back(*o);
    std::vector<OutputTarget> targets;
    if (Status st = resolve_outputs(outputs, rule, targets); !st.ok) return fail(st);
    for (const OutputTarget& t : targets)
        if (t.kind == OutputTarget::Kind::Descriptor && t.fd == 1 && a.stats)
            return usage_error(Status::error({}, "--stats prints to standard output, which " + t.path + " already takes"));
    // After the output rule, which says first when -o names the input itself.
    if (Status st = check_image_output(a.output); !st.ok) return usage_error(st);

    pipeline::Model model;
    pipeline::LoadOptions load_options = a.load;
    load_options.limits = context.limits;
    load_options.optimize = !a.no_optimize;
    load_options.overlays = true;  // `#` and `%` as OpenSCAD's preview draws them
    if (a.optimize && a.no_optimize) return usage_error(Status::error({}, "give --optimize or --no-optimize, not both"));
    // One frame on the CPU tracer: optimize only where it pays back within it (optimizer/one_shot.h).
    // The GPU traces the root union as one tree, so there the optimizer always runs.
    if (!a.optimize && a.renderer == "cpu") load_options.one_shot_pixels = uint64_t(w) * uint64_t(h);
    if (Status st = pipeline::load(a.input, load_options, model); !st.ok) return fail(st);
    print_diagnostics(model.diagnostics);
    if (model.scene.empty()) std::fprintf(stderr, "csgray: warning: %s: the model is empty\n", a.input.c_str());

    pipeline::BackendOptions options;
    options.renderer.threads = a.threads;
    options.renderer.max_iterations = a.max_iterations;
    options.openscad = a.load.openscad;
    Diagnostics backend_diagnostics;
    options.diagnostics = &backend_diagnostics;
    std::unique_ptr<Renderer> renderer;
    Status created = backend->create(model, options, renderer);
    print_diagnostics(backend_diagnostics);
    if (!created.ok) return fail(created);
    const FlatScene& scene = pipeline::traced_scene(*backend, model);
    // The preview's `#` and `%` objects, composited over the model (core/translucent_layers.h).
    pipeline::OverlayRenderers overlays;
    if (Status st = pipeline::create_overlay_renderers(*backend, model, options, overlays); !st.ok) return fail(st);

    Camera cam;
    if (Status st = make_camera(a, scene, w, h, cam); !st.ok) return fail(st);
    TraceStats stats;
    Frame frame;
    // A device failure mid-frame leaves misses, not a picture: report it instead of writing one.
    if (Status st = render_frame(*renderer, scene, cam, w, h, stats, frame, look, overlays.passes); !st.ok) return fail(st);
    draw_axes(cam, axes, frame);  // --view=axes,scales, into the color image only

    if (!a.output.empty()) {
        std::string png;
        if (Status st = encode_png(frame, png); !st.ok) {
            st.where.file = a.output;
            return fail(st);
        }
        if (Status st = write_output(a.output, png, rule); !st.ok) return fail(st);
    }
    if (!a.depth.empty())
        if (Status st = write_output(a.depth, encode_depth_pfm(frame), rule); !st.ok) return fail(st);
    if (!a.normals.empty())
        if (Status st = write_output(a.normals, encode_normals_pfm(frame), rule); !st.ok) return fail(st);
    if (!a.ids.empty())
        if (Status st = write_output(a.ids, encode_ids_pfm(frame), rule); !st.ok) return fail(st);

    if (a.stats) {
        double ms = stats.seconds * 1e3;
        std::printf("renderer        %s\n", renderer->name().c_str());
        // Which GL device ran it: llvmpipe and a real GPU differ by orders of magnitude.
        if (std::string device = renderer->device(); !device.empty())
            std::printf("device          %s\n", device.c_str());
        std::printf("size            %dx%d\n", w, h);
        std::printf("primitives      %zu\n", scene.primitives.size());
        std::printf("nodes           %zu\n", scene.nodes.size());
        std::printf("tree height     %u%s\n", scene.height, &scene == &model.scene && model.optimized ? " (optimized)" : "");
        if (!model.optimize_decision.empty()) std::printf("optimizer       %s\n", model.optimize_decision.c_str());
        std::printf("rays            %llu\n", (unsigned long long)stats.rays);
        std::printf("ms per frame    %.3f\n", ms);
        std::printf("Mrays/s         %.3f\n", stats.seconds > 0 ? stats.rays / stats.seconds / 1e6 : 0.0);
        std::printf("max stack depth %u\n", stats.max_depth);
        std::printf("max iterations  %u\n", stats.max_iterations);
        std::printf("aborted rays    %llu\n", (unsigned long long)stats.aborted);
    }
    if (stats.aborted > 0)
        std::fprintf(stderr, "csgray: warning: %llu rays hit the iteration bound (--max-iterations) and show as misses\n",
                     (unsigned long long)stats.aborted);
    return 0;
}

}  // namespace

void add_render_command(CLI::App& app, const CliContext& context) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Ray-trace a model to a PNG image and optional per-pixel data");
    cmd->add_option("input", args->input, model_argument_help(true))->required();
    cmd->add_option("-o,--output", args->output, "Color image to write (PNG); - writes it to standard output, as openscad -o - does");
    cmd->add_flag("--force", args->force, kForceHelp);
    add_renderer_option(*cmd, args->renderer);
    cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
    cmd->add_option("--eye", args->eye, "Camera position X,Y,Z (default: fit the model from OpenSCAD's default angle)");
    cmd->add_option("--target", args->target, "Point the camera looks at X,Y,Z (default: the model's center)");
    cmd->add_option("--up", args->up, "Camera up vector X,Y,Z")->capture_default_str();
    cmd->add_option("--fov", args->fov, "Vertical field of view in degrees")->capture_default_str();
    cmd->add_option("--depth", args->depth, "Write depth (distance from the eye; with --projection=o from OpenSCAD's near plane; +inf for a miss) as a 1-channel PFM");
    cmd->add_option("--normals", args->normals, "Write unit normals as a 3-channel PFM (zero for a miss)");
    cmd->add_option("--ids", args->ids, "Write primitive ids (input order, first = 0; -1 for a miss) as a 1-channel PFM");
    cmd->add_flag("--stats", args->stats,
                  "Print rays, ms per frame, Mrays/s, tree height, max stack depth and max loop iterations");
    cmd->add_flag("--no-optimize", args->no_optimize,
                  "Trace the tree as written (binarised left-deep) instead of the optimized one");
    cmd->add_flag("--optimize", args->optimize,
                  "Always optimize (default with --renderer cpu: only where the optimizer pays back within this "
                  "frame, see --stats)");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd->add_option("--max-iterations", args->max_iterations,
                    "Per-ray bound on traversal steps; a ray past it is counted and shown as a miss (0: automatic)")
        ->capture_default_str();
    add_model_options(*cmd, args->load);
    add_openscad_camera_options(*cmd, args->openscad_camera);
    add_openscad_view_option(*cmd, args->view);
    add_look_options(*cmd, args->look);
    cmd->callback([args, &context] { throw CLI::RuntimeError(run_render(*args, context)); });
}

}  // namespace csgray::cli
