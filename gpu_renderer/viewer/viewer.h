// `csgray view FILE`: an interactive window over the CSG tracers. Where the GL device is a
// software rasterizer (Mesa llvmpipe and the like) or with --renderer cpu, frames are traced by
// the CPU tracer on all cores and shown through GL, progressively: while the camera moves a
// coarse frame (every n-th pixel each way, upscaled; n chosen so that it traces in about
// 40 ms), full resolution once it stops; elsewhere,
// or with --renderer gpu, by the GL compute tracer. stderr says which runs and why.
// OpenSCAD-like controls (left drag rotates, right drag pans, wheel zooms; OpenSCAD's view
// presets Ctrl+4 top .. Ctrl+0 diagonal, also on the plain digits; C centres, F or Ctrl+Shift+V
// fits, R resets, Ctrl+] / Ctrl+[ zoom, Ctrl+2 hides the axes and grid, P toggles perspective and
// orthogonal, O toggles the optimizer,
// I the overlay, ? the key help, Q/Esc quits). An overlay shows FPS, the renderer and the
// primitive count (the FPS is in the title too); click to pick a primitive (highlighted, its
// file:line printed); reload when the file changes and has stopped changing (camera kept; a
// broken save prints its error and keeps the last good model); a ground grid and axes occluded
// by the traced surface. The first frame is `csgray render`'s default view. For scripts and
// tests: --frames N (then the measured FPS and the final camera as OpenSCAD's --camera are
// printed), --screenshot OUT.png, --pick X,Y, --keys (pressed before the first frame), --spin
// (a new view every frame). No GL or GLFW types here: the CLI includes it.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/flat_scene.h"
#include "core/color_scheme.h"
#include "core/status.h"
#include "gpu_renderer/viewer/key_script.h"

namespace csgray::viewer {

// Reads and flattens a model (the CLI passes pipeline::load, so the viewer reads every format
// the CLI does without depending on it); warnings are the loader's to print.
// `overlays`: the model's `#` and `%` scenes (not part of it), which the CPU frame path draws
// translucent as render does; the GL tracer leaves them out.
struct LoadedScene {
    FlatScene scene;
    std::vector<FlatScene> overlays;
};
using ModelLoader = std::function<Status(const std::string& path, bool optimize, LoadedScene& out)>;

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
    enum class Tracer { automatic, cpu, gpu };  // automatic: cpu on a software rasterizer
    Tracer tracer = Tracer::automatic;
    // CPU path: the pixel step of the frames drawn while moving (1: none; 0: the step that traces
    // in about 40 ms at the last frame's cost per pixel, 2 to 16).
    int coarse = 0;
    std::vector<KeyPress> keys;     // pressed in order before the first frame
    double spin_degrees = 0;        // scripted runs: the view turns this far about z every frame
};

// The line `--frames N` prints, e.g. "csgray view: 29 frames in 2.104 s: 13.8 FPS (cpu; llvmpipe
// (LLVM 15.0.7, 256 bits); 28 coarse at 256x192)": frames after the first over their time.
std::string fps_line(int frames, double seconds, bool cpu, const std::string& device, int coarse_frames,
                     int coarse_width, int coarse_height);

// Runs the window; returns the exit status (0, or 1 after printing why).
int run_viewer(const ViewOptions& options, const ModelLoader& load);

}  // namespace csgray::viewer
