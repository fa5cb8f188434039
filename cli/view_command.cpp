#include "cli/view_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/camera_options.h"
#include "cli/look_options.h"
#include "cli/command_support.h"
#include "cli/vector_option.h"
#include "core/output_target.h"
#include "gpu_renderer/viewer/viewer.h"
#include "pipeline/model.h"
#include "pipeline/paper_scenes.h"

namespace csgray::cli {

namespace {

struct ViewArgs {
    std::string input, size = "1024x768", screenshot, renderer = "auto", keys;
    std::vector<std::string> picks;
    bool no_optimize = false, animate = false, force = false;
    double speed = 600;  // simulated seconds per second of --animate
    double spin = 0;     // degrees per scripted frame
    int frames = 0, coarse = 0;
    OpenScadCameraArgs openscad;  // OpenSCAD's --camera, --imgsize, --viewall, --autocenter, --projection
    pipeline::LoadOptions load;   // --fidelity; .scad input: --openscad PATH, -D name=value
    LookArgs look;                // --colorscheme, --render, --preview
};

// The viewer's flags are checked here, before a window opens; a fault in them is the command line's.
int usage(const std::string& message) { return usage_error(Status::error({}, message)); }

int run_view(const ViewArgs& a, const CliContext& context) {
    viewer::ViewOptions o;
    o.path = a.input;
    if (Status st = parse_size_option("--size", a.size, o.width, o.height); !st.ok) return usage_error(st);
    if (Status st = openscad_image_size(a.openscad, o.width, o.height); !st.ok) return usage_error(st);
    if (Status st = resolve_look(a.look, a.input, o.look); !st.ok) return usage_error(st);
    if (a.openscad.any()) {
        // Flag errors (a malformed --camera, an unknown --projection) before any window opens.
        Camera probe;
        if (Status st = openscad_camera(a.openscad, Box{}, o.width, o.height, probe); !st.ok) return usage_error(st);
        o.start_camera = [args = a.openscad](const Box& bounds, int width, int height, Camera& out) {
            return openscad_camera(args, bounds, width, height, out);
        };
    }
    o.optimize = !a.no_optimize;
    o.frames = a.frames;
    if (a.renderer == "cpu") o.tracer = viewer::ViewOptions::Tracer::cpu;
    else if (a.renderer == "gpu") o.tracer = viewer::ViewOptions::Tracer::gpu;
    else if (a.renderer != "auto") return usage("--renderer expects auto, cpu or gpu, got '" + a.renderer + "'");
    if (a.coarse < 0 || a.coarse > 64) return usage("--coarse expects a pixel step from 1 to 64, or 0 (automatic)");
    o.coarse = a.coarse;
    if (!a.keys.empty())
        if (Status st = viewer::parse_keys(a.keys, o.keys); !st.ok) return usage_error(st);
    if (a.spin != 0 && o.frames <= 0) return usage("--spin needs --frames N (a scripted run)");
    o.spin_degrees = a.spin;
    o.screenshot = a.screenshot;
    if (!o.screenshot.empty() && o.frames <= 0) return usage("--screenshot needs --frames N (the frame to capture)");
    if (!o.screenshot.empty()) {
        // Checked before a window opens, and again when the frame is written (the viewer's
        // save_screenshot): never the model shown, an existing file only with --force.
        OutputRule rule;
        rule.force = a.force;
        rule.inputs = {a.input};
        OutputTarget target;
        if (Status st = resolve_output(o.screenshot, rule, target); !st.ok) return cli::fail(st);
        o.screenshot_force = a.force;
    }
    for (const std::string& p : a.picks) {
        int x = 0, y = 0;
        char tail = 0;
        if (std::sscanf(p.c_str(), "%d,%d%c", &x, &y, &tail) != 2 || x < 0 || y < 0)
            return usage("--pick expects X,Y pixel coordinates (row 0 at the top), got '" + p + "'");
        o.picks.push_back({x, y});
    }
    pipeline::LoadOptions load = a.load;
    load.limits = context.limits;
    load.flatten.root_operands_as_objects = a.animate;
    pipeline::PaperSceneName paper;
    if (pipeline::names_paper_scene(a.input, paper)) {
        // A generated scene: no file to watch, and the satellites' orbits for --animate. Generated
        // once; the optimizer toggle (O) re-flattens the same tree.
        auto generated = std::make_shared<pipeline::Model>();
        load.optimize = false;
        if (Status st = pipeline::load(a.input, load, *generated); !st.ok) return cli::fail(st);
        if (a.animate && generated->satellites.orbits.empty()) return usage("--animate needs a satellites scene");
        viewer::ModelLoader generated_loader = [generated, load](const std::string&, bool optimize, viewer::LoadedScene& out) {
            pipeline::LoadOptions again = load;
            again.optimize = optimize;
            pipeline::Model m;
            if (Status st = pipeline::model_from_tree(generated->tree, generated->path, again, m); !st.ok) return st;
            out.scene = std::move(m.scene);
            return Status::success();
        };
        if (a.animate) {
            double speed = a.speed;
            o.motion = [generated, speed](double seconds, std::vector<Affine>& to_world) {
                to_world = pipeline::satellite_motion(generated->satellites, generated->satellites.orbits.size() + 1, seconds * speed);
                return Status::success();
            };
        }
        return viewer::run_viewer(o, generated_loader) == 0 ? kExitOk : kExitFailure;
    }
    if (a.animate) return usage("--animate needs a satellites scene by name (satellites-a|b|c)");
    // The viewer reloads through this on every change; warnings are printed each time.
    viewer::ModelLoader loader = [load](const std::string& path, bool optimize, viewer::LoadedScene& out) {
        pipeline::LoadOptions options = load;
        options.optimize = optimize;
        options.overlays = true;  // `#` and `%`, as render draws them
        pipeline::Model model;
        if (Status st = pipeline::load(path, options, model); !st.ok) return st;
        print_diagnostics(model.diagnostics);
        out.scene = std::move(model.scene);
        for (const pipeline::Overlay& o : model.overlays) out.overlays.push_back(o.model->scene);
        return Status::success();
    };
    return viewer::run_viewer(o, loader) == 0 ? kExitOk : kExitFailure;
}

}  // namespace

void add_view_command(CLI::App& app, const CliContext& context) {
    auto args = std::make_shared<ViewArgs>();
    CLI::App* cmd = app.add_subcommand(
        "view", "Interactive viewer: left drag rotates, right drag pans, wheel zooms; OpenSCAD's view presets "
                "(Ctrl+4 top, 5 bottom, 6 left, 7 right, 8 front, 9 back, 0 diagonal; also the plain digits), C centres, "
                "F fits, R resets, Ctrl+] / Ctrl+[ zoom, Ctrl+2 axes and grid, P perspective/orthogonal, O toggles the optimizer, I the overlay, "
                "? the key help, Q quits; click picks a primitive; reloads when the file changes. Traces on the CPU "
                "where GL is a software rasterizer (llvmpipe), else on the GPU");
    cmd->add_option("input", args->input, model_argument_help(true))->required();
    cmd->add_flag("--animate", args->animate, "Satellites orbit (satellites-a|b|c): the top level is rebuilt every frame");
    cmd->add_option("--speed", args->speed, "Simulated seconds per second with --animate")->capture_default_str();
    cmd->add_option("--size", args->size, "Window size WxH")->capture_default_str();
    add_openscad_camera_options(*cmd, args->openscad);
    add_look_options(*cmd, args->look);
    cmd->add_flag("--no-optimize", args->no_optimize, "Start with the tree as written (O toggles)");
    add_model_options(*cmd, args->load);
    cmd->add_option("--renderer", args->renderer,
                    "auto: the CPU tracer where GL is a software rasterizer, else the GPU; cpu or gpu forces one")
        ->capture_default_str();
    cmd->add_option("--coarse", args->coarse, "CPU tracer: the pixel step of the frames drawn while the view moves (1: full "
                                              "resolution always; 0: the step that traces in about 40 ms)")
        ->capture_default_str();
    cmd->add_option("--frames", args->frames,
                    "Draw N frames, then exit (0: until the window closes); prints the FPS of the frames after the "
                    "first and the final view as --camera=...")
        ->capture_default_str();
    cmd->add_option("--keys", args->keys,
                    "Press these keys before the first frame, comma-separated: e.g. ctrl+4,?,i (ctrl+, shift+, alt+ "
                    "and a-z, 0-9, [, ], esc or ?)");
    cmd->add_option("--spin", args->spin, "With --frames: turn the view this many degrees about z every frame (to time "
                                          "a moving view)");
    cmd->add_option("--screenshot", args->screenshot, "Write the last frame as PNG, as on screen (grid and overlay included; --keys i,ctrl+2 "
                                                          "leaves the model alone, as render draws it); needs --frames");
    cmd->add_flag("--force", args->force, kForceHelp);
    cmd->add_option("--pick", args->picks,
                    "Pick the primitive at pixel X,Y (row 0 at the top) after the first frame: prints its id and "
                    "file:line and highlights it; repeatable");
    cmd->callback([args, &context] { throw CLI::RuntimeError(run_view(*args, context)); });
}

}  // namespace csgray::cli
