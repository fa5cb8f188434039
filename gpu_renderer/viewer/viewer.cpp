#include "gpu_renderer/viewer/viewer.h"

#include "core/object_level.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "gpu_renderer/viewer/cpu_view_pass.h"
#include "gpu_renderer/viewer/csg_view_pass.h"
#include "gpu_renderer/viewer/file_watch.h"
#include "gpu_renderer/viewer/glfw_window.h"
#include "gpu_renderer/viewer/grid_axes.h"
#include "gpu_renderer/viewer/orbit_camera.h"
#include "gpu_renderer/viewer/overlay.h"
#include "gpu_renderer/viewer/screenshot.h"
#include "gpu_renderer/viewer/software_gl.h"

namespace csgray::viewer {

namespace {

const char* kind_name(uint32_t kind) {
    switch (kind) {
        case CSG_PRIM_BOX: return "cube";
        case CSG_PRIM_SPHERE: return "sphere";
        case CSG_PRIM_CONE: return "cylinder";
        case CSG_PRIM_CONVEX: return "polyhedron";
        case CSG_PRIM_TORUS: return "torus";
        default: return "mesh";
    }
}

// One window's state. Member order matters: the GL objects are destroyed before the window
// that owns their context.
class ViewerApp {
public:
    ViewerApp(const ViewOptions& options, const ModelLoader& load)
        : options_(options), load_(load), watch_(options.path) {}
    int run();

private:
    bool load(bool optimize);
    void draw_frame(int width, int height, bool final_frame);
    int32_t print_pick(int x, int y);
    void update_title(double fps);
    void update_overlay(int height);
    int coarse_step(int width, int height) const;
    Status choose_tracer();
    static ViewerApp& of(GLFWwindow* w) { return *static_cast<ViewerApp*>(glfwGetWindowUserPointer(w)); }
    void on_button(int button, int action);
    void on_cursor(double x, double y);
    void on_key(int key, int action, int mods);
    void on_char(unsigned codepoint);
    // One key and what it does; `help` empty: an alias of the line above in the key help.
    struct Binding {
        int key, mods;
        const char* label;
        const char* help;
        void (*act)(ViewerApp&);
    };
    static const std::vector<Binding>& bindings();
    static std::vector<std::string> key_help();
    void print_camera() const;
    void framebuffer_pixel(double x, double y, int& px, int& py) const;
    void reset_camera(int width, int height);
    void fit() {
        int fw = 1, fh = 1;
        glfwGetFramebufferSize(window_.handle(), &fw, &fh);
        camera_.fit(scene_.bounds, fw, fh);
    }
    void reset() {
        int fw = 1, fh = 1;
        glfwGetFramebufferSize(window_.handle(), &fw, &fh);
        reset_camera(fw, fh);
    }

    const ViewOptions& options_;
    const ModelLoader& load_;
    GlfwWindow window_;
    CsgViewPass pass_;
    CpuViewPass cpu_;
    Overlay overlay_;
    GridAxes grid_;
    OrbitCamera camera_;
    FlatScene scene_;
    std::vector<FlatScene> overlays_;  // `#` and `%` (the CPU frame path draws them)
    bool optimized_ = true;
    int32_t highlight_ = -1;
    FileWatch watch_;
    bool loaded_ = false;  // a model is on screen, which a failed reload keeps
    bool left_ = false, right_ = false;
    double last_x_ = 0, last_y_ = 0, dragged_ = 0;
    // The tracer in use and why (said on stderr and in the overlay).
    bool use_cpu_ = false;
    std::string device_;
    // CPU path, progressive: what the shown frame was traced for.
    bool traced_ = false, retrace_ = true, idle_ = false;
    Camera traced_camera_;
    int traced_w_ = 0, traced_h_ = 0, traced_step_ = 0, traced_highlight_ = -1;
    int coarse_frames_ = 0, coarse_w_ = 0, coarse_h_ = 0;
    // On screen: the axes and grid (Ctrl+2), the overlay (I), the key help (?).
    bool show_axes_ = true, show_overlay_ = true, show_help_ = false;
    double fps_ = 0;
};

bool same_view(const Camera& a, const Camera& b) {
    auto eq = [](Vec3 u, Vec3 v) { return u.x == v.x && u.y == v.y && u.z == v.z; };
    return eq(a.eye, b.eye) && eq(a.target, b.target) && eq(a.up, b.up) && a.fov_degrees == b.fov_degrees &&
           a.projection == b.projection;
}

bool ViewerApp::load(bool optimize) {
    LoadedScene loaded;
    Status st = load_(options_.path, optimize, loaded);
    FlatScene& scene = loaded.scene;
    // The GPU pass may refuse the scene too (a tree too deep for its stack).
    if (st.ok && !use_cpu_) st = pass_.set_scene(scene);
    if (!st.ok) {
        // A save that does not parse (or is still being written) replaces nothing on screen.
        std::fprintf(stderr, "csgray view: %s%s\n", st.to_string().c_str(),
                     loaded_ ? " (keeping the last model that loaded)" : "");
        return false;
    }
    loaded_ = true;
    cpu_.clear();  // its tracer refers to the scene being replaced
    scene_ = std::move(scene);
    overlays_ = std::move(loaded.overlays);
    if (use_cpu_) cpu_.set_scene(scene_, overlays_);
    retrace_ = true;
    optimized_ = optimize;
    double reach = grid_.set_bounds(scene_.bounds);
    camera_.set_scene_sphere(scene_.bounds.empty() ? Vec3{} : scene_.bounds.center(), reach);
    std::printf("csgray view: %s: %zu primitives, tree height %u%s\n", options_.path.c_str(), scene_.primitives.size(),
                scene_.height, optimize ? " (optimized)" : " (as written)");
    std::fflush(stdout);
    return true;
}

void ViewerApp::draw_frame(int width, int height, bool final_frame) {
    glViewport(0, 0, width, height);  // follows window resizes
    // The look's background (its top colour: a gradient is render's only), depth cleared to the far plane.
    const Rgb8 bg = options_.look.background;
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    double zx = 0, zy = 0;
    camera_.depth_row(zx, zy);  // the projection's z row, the same one view_projection() uses for the grid
    const float row_x = float(zx), row_y = float(zy);
    idle_ = false;
    if (use_cpu_) {
        // Progressive: a coarse frame while the view moves, the full one once it has stopped;
        // an unchanged view shows the last frame again without tracing.
        const Camera c = camera_.camera();
        const bool moved = traced_ && (!same_view(c, traced_camera_) || width != traced_w_ || height != traced_h_ ||
                                       bool(options_.motion));
        const bool stale = !traced_ || moved || retrace_ || highlight_ != traced_highlight_;
        int step = 0;
        if (stale) step = moved && !retrace_ && !final_frame ? coarse_step(width, height) : 1;
        else if (traced_step_ > 1) step = 1;
        if (step > 0) {
            if (Status st = cpu_.trace(c, width, height, step, highlight_); !st.ok)
                std::fprintf(stderr, "csgray view: %s\n", st.to_string().c_str());
            traced_ = true, retrace_ = false;
            traced_camera_ = c, traced_w_ = width, traced_h_ = height, traced_step_ = step, traced_highlight_ = highlight_;
            if (step > 1) ++coarse_frames_, coarse_w_ = cpu_.traced_width(), coarse_h_ = cpu_.traced_height();
        }
        idle_ = step == 0;
        cpu_.draw(width, height, row_x, row_y, camera_.projection == Projection::Orthographic);
    } else {
        pass_.draw(camera_.camera(), width, height, highlight_, row_x, row_y);
    }
    if (show_axes_) grid_.draw(camera_.view_projection(width, height));
    if (show_overlay_) {
        update_overlay(height);
        overlay_.draw(width, height);
    }
}

int ViewerApp::coarse_step(int width, int height) const {
    if (options_.coarse > 0) return options_.coarse;
    // Automatic: the step at which the last frame's cost per pixel traces a frame in about 40 ms,
    // so a heavy model on few cores still moves with the mouse.
    const double pixels = double(cpu_.traced_width()) * cpu_.traced_height();
    if (!(pixels > 0) || !(cpu_.trace_seconds() > 0)) return 4;
    const double affordable = 0.04 * pixels / cpu_.trace_seconds();
    const int step = int(std::ceil(std::sqrt(double(width) * height / std::max(affordable, 1.0))));
    return std::clamp(step, 2, 16);
}

int32_t ViewerApp::print_pick(int x, int y) {
    PickResult p = use_cpu_ ? cpu_.pick(x, y) : pass_.pick(x, y);
    if (p.primitive == kNoIndex || p.primitive >= scene_.primitives.size()) {
        std::printf("pick %d,%d: background\n", x, y);
        std::fflush(stdout);
        return -1;
    }
    std::string where = p.primitive < scene_.provenance.size() ? scene_.provenance[p.primitive].to_string() : "?";
    std::printf("pick %d,%d: primitive %d (%s) at %s\n", x, y, p.id,
                kind_name(scene_.primitives[p.primitive].info.x), where.c_str());
    std::fflush(stdout);
    return p.id;
}

void ViewerApp::update_title(double fps) {
    char title[512];
    std::snprintf(title, sizeof title, "csgray view - %s - %.1f FPS - %zu primitives, height %u, %s",
                  std::filesystem::path(options_.path).filename().c_str(), fps, scene_.primitives.size(),
                  scene_.height, optimized_ ? "optimized (O: as written)" : "as written (O: optimized)");
    glfwSetWindowTitle(window_.handle(), title);  // the FPS readout
    fps_ = fps;
}

void ViewerApp::update_overlay(int height) {
    char line[256];
    if (use_cpu_)
        std::snprintf(line, sizeof line, "%.1f FPS  CPU, %u CORES  TRACE %.0f MS%s  %zu PRIMITIVES  ? KEYS", fps_,
                      std::max(1u, std::thread::hardware_concurrency()), 1000 * cpu_.trace_seconds(),
                      traced_step_ > 1 ? " (COARSE)" : "", scene_.primitives.size());
    else
        std::snprintf(line, sizeof line, "%.1f FPS  GPU: %.40s  %zu PRIMITIVES  ? KEYS", fps_, device_.c_str(),
                      scene_.primitives.size());
    std::vector<std::string> lines{line};
    if (show_help_)
        for (const std::string& h : key_help()) lines.push_back(h);
    overlay_.set_text(lines, height >= 700 ? 2 : 1);  // readable at 1024x768, small in tests
}

void ViewerApp::framebuffer_pixel(double x, double y, int& px, int& py) const {
    int ww = 1, wh = 1, fw = 1, fh = 1;
    // Cursor positions are in window coordinates; pixels in framebuffer ones (HiDPI differs).
    glfwGetWindowSize(window_.handle(), &ww, &wh);
    glfwGetFramebufferSize(window_.handle(), &fw, &fh);
    px = int(x * fw / std::max(ww, 1));
    py = int(y * fh / std::max(wh, 1));
}

void ViewerApp::on_button(int button, int action) {
    bool down = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        // A left press and release without dragging is a click: pick what is under the cursor.
        if (!down && left_ && dragged_ < 3) {
            int px = 0, py = 0;
            framebuffer_pixel(last_x_, last_y_, px, py);
            int32_t id = print_pick(px, py);
            highlight_ = id == highlight_ ? -1 : id;  // clicking the picked one again clears it
        }
        left_ = down;
    }
    if (button == GLFW_MOUSE_BUTTON_RIGHT) right_ = down;
    if (down) dragged_ = 0;
}

void ViewerApp::on_cursor(double x, double y) {
    double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x, last_y_ = y;
    if (!left_ && !right_) return;
    dragged_ += std::fabs(dx) + std::fabs(dy);
    if (left_) camera_.rotate(dx, dy);
    int ww = 1, wh = 1;
    glfwGetWindowSize(window_.handle(), &ww, &wh);  // pan in window units: the model follows the cursor
    if (right_) camera_.pan(dx, dy, wh);
}

void ViewerApp::reset_camera(int width, int height) {
    camera_.reset(scene_.bounds, width, height);
    if (!options_.start_camera) return;
    Camera start;
    if (Status st = options_.start_camera(scene_.bounds, width, height, start); !st.ok) {
        // Checked before the window opened; a reload can still change the bounds it depends on.
        std::fprintf(stderr, "csgray: %s; using the default view\n", st.to_string().c_str());
        return;
    }
    camera_.look(start);
}

const std::vector<ViewerApp::Binding>& ViewerApp::bindings() {
    // OpenSCAD 2021.01's View menu (src/MainWindow.ui, MainWindow::viewAngle*): a preset sets the
    // rotation only, as object_rot there; here as --camera's rot_x (tilt) and rot_z (azimuth),
    // rot = (90 - object_rot.x, 0, -object_rot.z).
    static const std::vector<Binding> table = {
        {GLFW_KEY_4, GLFW_MOD_CONTROL, "CTRL+4 OR 4", "TOP", [](ViewerApp& a) { a.camera_.set_angles(0, 0); }},
        {GLFW_KEY_4, 0, "", "", [](ViewerApp& a) { a.camera_.set_angles(0, 0); }},
        {GLFW_KEY_5, GLFW_MOD_CONTROL, "CTRL+5 OR 5", "BOTTOM", [](ViewerApp& a) { a.camera_.set_angles(-180, 0); }},
        {GLFW_KEY_5, 0, "", "", [](ViewerApp& a) { a.camera_.set_angles(-180, 0); }},
        {GLFW_KEY_6, GLFW_MOD_CONTROL, "CTRL+6 OR 6", "LEFT", [](ViewerApp& a) { a.camera_.set_angles(90, -90); }},
        {GLFW_KEY_6, 0, "", "", [](ViewerApp& a) { a.camera_.set_angles(90, -90); }},
        {GLFW_KEY_7, GLFW_MOD_CONTROL, "CTRL+7 OR 7", "RIGHT", [](ViewerApp& a) { a.camera_.set_angles(90, -270); }},
        {GLFW_KEY_7, 0, "", "", [](ViewerApp& a) { a.camera_.set_angles(90, -270); }},
        {GLFW_KEY_8, GLFW_MOD_CONTROL, "CTRL+8 OR 8", "FRONT", [](ViewerApp& a) { a.camera_.set_angles(90, 0); }},
        {GLFW_KEY_8, 0, "", "", [](ViewerApp& a) { a.camera_.set_angles(90, 0); }},
        {GLFW_KEY_9, GLFW_MOD_CONTROL, "CTRL+9 OR 9", "BACK", [](ViewerApp& a) { a.camera_.set_angles(90, -180); }},
        {GLFW_KEY_9, 0, "", "", [](ViewerApp& a) { a.camera_.set_angles(90, -180); }},
        {GLFW_KEY_0, GLFW_MOD_CONTROL, "CTRL+0 OR 0", "DIAGONAL", [](ViewerApp& a) { a.camera_.set_angles(55, 25); }},
        {GLFW_KEY_0, 0, "", "", [](ViewerApp& a) { a.camera_.set_angles(55, 25); }},
        // View > Center has no key in OpenSCAD.
        {GLFW_KEY_C, 0, "C", "CENTER ON THE ORIGIN", [](ViewerApp& a) { a.camera_.center(); }},
        {GLFW_KEY_F, 0, "F OR CTRL+SHIFT+V", "VIEW ALL", [](ViewerApp& a) { a.fit(); }},
        {GLFW_KEY_V, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT, "", "", [](ViewerApp& a) { a.fit(); }},
        {GLFW_KEY_R, 0, "R", "RESET THE VIEW", [](ViewerApp& a) { a.reset(); }},
        {GLFW_KEY_RIGHT_BRACKET, GLFW_MOD_CONTROL, "CTRL+] CTRL+[", "ZOOM IN, OUT", [](ViewerApp& a) { a.camera_.zoom(1); }},
        {GLFW_KEY_LEFT_BRACKET, GLFW_MOD_CONTROL, "", "", [](ViewerApp& a) { a.camera_.zoom(-1); }},
        // OpenSCAD binds no key to View > Perspective / Orthogonal; P is free in its key map.
        {GLFW_KEY_P, 0, "P", "PERSPECTIVE OR ORTHOGONAL", [](ViewerApp& a) {
             a.camera_.projection = a.camera_.projection == Projection::Orthographic ? Projection::Perspective
                                                                                      : Projection::Orthographic;
         }},
        {GLFW_KEY_2, GLFW_MOD_CONTROL, "CTRL+2", "AXES AND GRID", [](ViewerApp& a) { a.show_axes_ = !a.show_axes_; }},
        {GLFW_KEY_O, 0, "O", "OPTIMIZED OR AS WRITTEN", [](ViewerApp& a) { a.load(!a.optimized_); }},
        {GLFW_KEY_I, 0, "I", "THIS OVERLAY", [](ViewerApp& a) { a.show_overlay_ = !a.show_overlay_; }},
        {GLFW_KEY_Q, 0, "Q OR ESC", "QUIT", [](ViewerApp& a) { glfwSetWindowShouldClose(a.window_.handle(), GLFW_TRUE); }},
        {GLFW_KEY_ESCAPE, 0, "", "", [](ViewerApp& a) { glfwSetWindowShouldClose(a.window_.handle(), GLFW_TRUE); }},
    };
    return table;
}

std::vector<std::string> ViewerApp::key_help() {
    std::vector<std::string> lines{"LEFT DRAG ROTATES, RIGHT DRAG PANS, WHEEL ZOOMS, CLICK PICKS"};
    for (const Binding& b : bindings()) {
        if (!*b.help) continue;
        char line[96];
        std::snprintf(line, sizeof line, "%-18s %s", b.label, b.help);
        lines.push_back(line);
    }
    lines.push_back("?                  THIS HELP");
    return lines;
}

void ViewerApp::on_key(int key, int action, int mods) {
    if (action != GLFW_PRESS) return;
    // Caps and num lock do not make another key.
    mods &= GLFW_MOD_CONTROL | GLFW_MOD_SHIFT | GLFW_MOD_ALT | GLFW_MOD_SUPER;
    for (const Binding& b : bindings())
        if (b.key == key && b.mods == mods) {
            b.act(*this);
            return;
        }
}

// '?' is a character, not a key: it sits on a different key (and shift state) per layout.
void ViewerApp::on_char(unsigned codepoint) {
    if (codepoint == '?') show_help_ = !show_help_;
}

void ViewerApp::print_camera() const {
    // OpenSCAD's gimbal --camera (translate, rot, distance): `csgray render --camera=...` (and
    // openscad) show the same view.
    Vec3 t = camera_.target();
    std::printf("csgray view: camera --camera=%.9g,%.9g,%.9g,%.9g,0,%.9g,%.9g%s\n", t.x, t.y, t.z, camera_.tilt(),
                camera_.azimuth(), camera_.distance(),
                camera_.projection == Projection::Orthographic ? " --projection=o" : "");
    std::fflush(stdout);
}

Status ViewerApp::choose_tracer() {
    const GLubyte* r = glGetString(GL_RENDERER);
    device_ = r ? reinterpret_cast<const char*>(r) : "an unnamed GL device";
    const bool software = is_software_rasterizer(device_);
    using Tracer = ViewOptions::Tracer;
    use_cpu_ = options_.tracer == Tracer::cpu || (options_.tracer == Tracer::automatic && software);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    if (use_cpu_)
        std::fprintf(stderr, "csgray view: tracing on the CPU (%u cores), shown through GL: %s\n", cores,
                     options_.tracer == Tracer::cpu
                         ? "--renderer cpu"
                         : ("GL_RENDERER '" + device_ + "' is a software rasterizer (--renderer gpu forces the GL tracer)").c_str());
    else
        std::fprintf(stderr, "csgray view: tracing on the GPU ('%s'): %s\n", device_.c_str(),
                     options_.tracer == Tracer::gpu
                         ? (software ? "--renderer gpu (a software rasterizer: --renderer cpu is faster here)" : "--renderer gpu")
                         : "a hardware GL device (--renderer cpu forces the CPU tracer)");
    if (use_cpu_) return cpu_.init();
    return pass_.init(window_.gl_major(), window_.gl_minor());
}

int ViewerApp::run() {
    Status st = window_.open(options_.width, options_.height, "csgray view - " + options_.path);
    if (st.ok) st = choose_tracer();
    pass_.set_look(options_.look);
    cpu_.set_look(options_.look);
    if (st.ok) st = grid_.init();
    if (st.ok) st = overlay_.init();
    if (!st.ok) {
        std::fprintf(stderr, "csgray view: %s\n", st.to_string().c_str());
        return 1;
    }
    if (!load(options_.optimize)) return 1;
    GLFWwindow* w = window_.handle();
    // Callbacks reach this object through the window's user pointer.
    glfwSetWindowUserPointer(w, this);
    glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int b, int a, int) { of(win).on_button(b, a); });
    glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) { of(win).on_cursor(x, y); });
    glfwSetScrollCallback(w, [](GLFWwindow* win, double, double dy) { of(win).camera_.zoom(dy); });
    glfwSetKeyCallback(w, [](GLFWwindow* win, int k, int, int a, int m) { of(win).on_key(k, a, m); });
    glfwSetCharCallback(w, [](GLFWwindow* win, unsigned c) { of(win).on_char(c); });
    // Scripted runs do not wait for vertical sync; interactive ones do not render faster than shown.
    glfwSwapInterval(options_.frames > 0 ? 0 : 1);
    glfwGetCursorPos(w, &last_x_, &last_y_);
    int width = 0, height = 0;
    glfwGetFramebufferSize(w, &width, &height);
    reset_camera(width, height);
    // Scripted key presses go through the same handlers as typed ones, before the first frame.
    for (const KeyPress& k : options_.keys) {
        if (k.codepoint) on_char(k.codepoint);
        else on_key(k.key, GLFW_PRESS, k.mods);
    }

    int rc = 0, counted = 0;
    auto since = std::chrono::steady_clock::now(), after_first = since;
    const double start_seconds = glfwGetTime();
    int frame = 0;
    for (; !glfwWindowShouldClose(w); ++frame) {
        // Input callbacks run here. A CPU frame that traced nothing waits for input instead
        // (the file watch still looks 20 times a second).
        if (idle_ && options_.frames == 0) glfwWaitEventsTimeout(0.05);
        else glfwPollEvents();
        bool reloaded = false;
        double load_seconds = 0;
        if (watch_.changed()) {  // the camera stays; a broken file keeps the last model
            const auto t0 = std::chrono::steady_clock::now();
            reloaded = load(optimized_);
            load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        glfwGetFramebufferSize(w, &width, &height);
        if (width <= 0 || height <= 0) {  // minimised
            glfwWaitEvents();
            continue;
        }
        if (options_.spin_degrees != 0 && frame > 0) camera_.turn(options_.spin_degrees);
        if (options_.motion) {
            double seconds = options_.frames > 0 ? frame / 30.0 : glfwGetTime() - start_seconds;
            std::vector<Affine> placements;
            ObjectLevel level;
            Status st = options_.motion(seconds, placements);
            if (st.ok && use_cpu_) st = cpu_.set_objects(placements);
            if (st.ok && !use_cpu_) st = build_object_level(scene_, placements, level);
            if (st.ok && !use_cpu_) st = pass_.set_objects(level);
            if (!st.ok) {
                std::fprintf(stderr, "csgray view: %s\n", st.to_string().c_str());
                return 1;
            }
        }
        bool last = options_.frames > 0 && frame + 1 >= options_.frames;
        draw_frame(width, height, last);
        if (frame == 0 && !options_.picks.empty()) {
            for (auto [x, y] : options_.picks)
                if (int32_t id = print_pick(x, y); id >= 0) highlight_ = id;  // the last primitive hit
            draw_frame(width, height, last);  // so even a one-frame screenshot shows the highlight
        }
        if (last && !options_.screenshot.empty()) {
            if (Status s = save_screenshot(options_.screenshot, width, height, options_.path, options_.screenshot_force); !s.ok) {
                std::fprintf(stderr, "csgray view: %s\n", s.to_string().c_str());
                rc = 1;
            }
        }
        glfwSwapBuffers(w);  // shows the frame
        if (reloaded) {
            // What an editing user waits for: from the save to the new model on screen.
            const double since_save =
                std::chrono::duration<double>(std::chrono::system_clock::now() - watch_.saved_at()).count();
            std::printf("csgray view: reloaded in %.3f s from the save to the first frame (loading %.3f s)\n", since_save,
                        load_seconds);
            std::fflush(stdout);
        }
        ++counted;
        if (frame == 0) {
            glFinish();  // the first frame (shader compiles, the first full trace) is not timed
            after_first = std::chrono::steady_clock::now();
        }
        double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
        if (secs >= 0.5 || last) {
            update_title(counted / secs);
            counted = 0;
            since = std::chrono::steady_clock::now();
        }
        if (last) break;
    }
    if (options_.frames > 0) {
        glFinish();
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - after_first).count();
        if (frame >= 1) {
            std::printf("%s\n", fps_line(frame, secs, use_cpu_, device_, coarse_frames_, coarse_w_, coarse_h_).c_str());
        }
        print_camera();
    }
    return rc;
}

}  // namespace

std::string fps_line(int frames, double seconds, bool cpu, const std::string& device, int coarse_frames,
                     int coarse_width, int coarse_height) {
    char line[512];
    const double fps = seconds > 0 ? frames / seconds : 0;
    std::snprintf(line, sizeof line, "csgray view: %d frames in %.3f s: %.1f FPS (%s; %s; %d coarse at %dx%d)", frames,
                  seconds, fps, cpu ? "cpu" : "gpu", device.c_str(), coarse_frames, coarse_width, coarse_height);
    return line;
}

int run_viewer(const ViewOptions& options, const ModelLoader& load) {
    ViewerApp app(options, load);
    return app.run();
}

}  // namespace csgray::viewer
