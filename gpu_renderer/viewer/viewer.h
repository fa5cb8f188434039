// `csgray view FILE`: an interactive window over the GPU tracer. OpenSCAD-like controls (left
// drag rotates, right drag pans, wheel zooms; F fits, R resets the view, O toggles the optimizer,
// Q/Esc quits), FPS in the title, click to pick a primitive (highlighted, its file:line printed),
// reload when the file changes and has stopped changing (camera kept; a broken save prints its
// error and keeps the last good model), a ground grid and axes occluded by the traced surface. For scripts and tests:
// --frames N, --screenshot OUT.png, --pick X,Y. No GL or GLFW types here: the CLI includes it.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/flat_scene.h"
#include "core/color_scheme.h"
#include "core/status.h"

namespace csgray::viewer {

// Reads and flattens a model (the CLI passes pipeline::load, so the viewer reads every format
// the CLI does without depending on it); warnings are the loader's to print.
using ModelLoader = std::function<Status(const std::string& path, bool optimize, FlatScene& out)>;

struct ViewOptions {
    std::string path;
    Look look;  // colours and background (core/color_scheme.h): --colorscheme, --render
    int width = 1024, height = 768;
    bool optimize = true;
    int frames = 0;                         // 0: until the window is closed
    std::string screenshot;                 // written after the last frame (needs frames > 0)
    bool screenshot_force = false;          // --force: an existing screenshot may be replaced
    std::vector<std::pair<int, int>> picks;  // pixels to pick after the first frame, row 0 at the top
    // Set for moving scenes: the objects' placements (FlatScene::objects) at a time in seconds
    // since the window opened (scripted runs: frame / 30). The viewer rebuilds and uploads the
    // object level every frame.
    std::function<Status(double seconds, std::vector<Affine>& to_world)> motion;
    // Set: the starting view (and the one R returns to) for a model with these bounds at this
    // framebuffer size, e.g. OpenSCAD's --camera; unset: csgray's fitted default view.
    std::function<Status(const Box& bounds, int width, int height, Camera& out)> start_camera;
};

// Runs the window; returns the exit status (0, or 1 after printing why).
int run_viewer(const ViewOptions& options, const ModelLoader& load);

}  // namespace csgray::viewer
