#include "cli/view_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/camera_options.h"
#include "cli/load_model.h"
#include "cli/paper_scene.h"
#include "cli/scad_options.h"
#include "core/flatten.h"
#include "optimizer/optimize.h"
#include "cli/vector_option.h"
#include "gpu_renderer/viewer/viewer.h"

namespace csgray::cli {

namespace {

struct ViewArgs {
    Limits limits;  // the --max-* flags
    std::string input, size = "1024x768", screenshot;
    std::vector<std::string> picks;
    bool no_optimize = false, animate = false;
    double speed = 600;  // simulated seconds per second of --animate
    int frames = 0;
    OpenScadCameraArgs openscad;  // OpenSCAD's --camera, --imgsize, --viewall, --autocenter, --projection
    openscad::ScadOptions scad;   // .scad input: --openscad PATH, -D name=value
};

int fail(const std::string& message) {
    std::fprintf(stderr, "csgray: %s\n", message.c_str());
    return 1;
}

int run_view(const ViewArgs& a) {
    viewer::ViewOptions o;
    o.path = a.input;
    if (!parse_size(a.size, o.width, o.height)) return fail("--size expects WxH (e.g. 1280x720), got '" + a.size + "'");
    if (Status st = openscad_image_size(a.openscad, o.width, o.height); !st.ok) return fail(st.to_string());
    if (a.openscad.any()) {
        // Flag errors (a malformed --camera, --projection=o) before any window opens.
        Camera probe;
        if (Status st = openscad_camera(a.openscad, Box{}, o.width, o.height, probe); !st.ok) return fail(st.to_string());
        o.start_camera = [args = a.openscad](const Box& bounds, int width, int height, Camera& out) {
            return openscad_camera(args, bounds, width, height, out);
        };
    }
    o.optimize = !a.no_optimize;
    o.frames = a.frames;
    o.screenshot = a.screenshot;
    if (!o.screenshot.empty() && o.frames <= 0) return fail("--screenshot needs --frames N (the frame to capture)");
    for (const std::string& p : a.picks) {
        int x = 0, y = 0;
        char tail = 0;
        if (std::sscanf(p.c_str(), "%d,%d%c", &x, &y, &tail) != 2 || x < 0 || y < 0)
            return fail("--pick expects X,Y pixel coordinates (row 0 at the top), got '" + p + "'");
        o.picks.push_back({x, y});
    }
    std::string family;
    char variant = 0;
    if (!std::filesystem::exists(a.input)) {
        if (!parse_paper_scene(a.input, family, variant))
            return fail(a.input + ": no such file (nor one of the paper's scenes city-a .. satellites-c)");
        // A generated scene: no file to watch, and the satellites' orbits for --animate.
        auto generated = std::make_shared<scenes::GeneratedScene>();
        if (Status st = scenes::generate_scene(family, variant, scenes::kDefaultSeed, *generated); !st.ok)
            return fail(st.to_string());
        bool animate = a.animate;
        if (animate && generated->satellites.orbits.empty()) return fail("--animate needs a satellites scene");
        viewer::ModelLoader generated_loader = [generated, animate](const std::string&, bool optimize, FlatScene& out) {
            FlattenOptions f;
            f.root_operands_as_objects = animate;
            out = optimize ? optimizer::optimize(generated->tree, nullptr, f) : flatten(generated->tree, f);
            return Status::success();
        };
        if (animate) {
            double speed = a.speed;
            o.motion = [generated, speed](double seconds, std::vector<Affine>& to_world) {
                to_world = satellite_motion(generated->satellites, generated->satellites.orbits.size() + 1, seconds * speed);
                return Status::success();
            };
        }
        return viewer::run_viewer(o, generated_loader);
    }
    if (a.animate) return fail("--animate needs a satellites scene by name (satellites-a|b|c)");
    // The viewer reloads through this on every change; warnings are printed each time.
    viewer::ModelLoader loader = [scad = a.scad, limits = a.limits](const std::string& path, bool optimize, FlatScene& out) {
        LoadedModel model;
        LoadOptions options;
        options.optimize = optimize;
        options.scad = scad;
        options.limits = limits;
        Status st = load_model(path, model, options);
        if (!st.ok) return st;
        for (const Diagnostic& w : model.warnings) std::fprintf(stderr, "csgray: warning: %s\n", w.to_string().c_str());
        out = std::move(model.scene);
        return Status::success();
    };
    return viewer::run_viewer(o, loader);
}

}  // namespace

void add_view_command(CLI::App& app, const Limits& limits) {
    auto args = std::make_shared<ViewArgs>();
    CLI::App* cmd = app.add_subcommand(
        "view", "Interactive GPU viewer: left drag rotates, right drag pans, wheel zooms, F fits, R resets, "
                "O toggles the optimizer, click picks a primitive; reloads when the file changes");
    cmd->add_option("input", args->input,
                    "Model file (.csg, .csgb, .json), or a paper scene generated in memory (city-a .. satellites-c)")
        ->required();
    cmd->add_flag("--animate", args->animate, "Satellites orbit (satellites-a|b|c): the top level is rebuilt every frame");
    cmd->add_option("--speed", args->speed, "Simulated seconds per second with --animate")->capture_default_str();
    cmd->add_option("--size", args->size, "Window size WxH")->capture_default_str();
    add_openscad_camera_options(*cmd, args->openscad);
    cmd->add_flag("--no-optimize", args->no_optimize, "Start with the tree as written (O toggles)");
    add_scad_options(*cmd, args->scad.openscad, args->scad.defines);
    cmd->add_option("--frames", args->frames, "Draw N frames, then exit (0: until the window closes)")
        ->capture_default_str();
    cmd->add_option("--screenshot", args->screenshot, "Write the last frame (grid included) as PNG; needs --frames");
    cmd->add_option("--pick", args->picks,
                    "Pick the primitive at pixel X,Y (row 0 at the top) after the first frame: prints its id and "
                    "file:line and highlights it; repeatable");
    cmd->callback([args, &limits] {
        args->limits = limits;
        throw CLI::RuntimeError(run_view(*args));
    });
}

}  // namespace csgray::cli
