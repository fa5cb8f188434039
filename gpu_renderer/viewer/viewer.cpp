#include "gpu_renderer/viewer/viewer.h"

#include "core/object_level.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "gpu_renderer/viewer/csg_view_pass.h"
#include "gpu_renderer/viewer/file_watch.h"
#include "gpu_renderer/viewer/glfw_window.h"
#include "gpu_renderer/viewer/grid_axes.h"
#include "gpu_renderer/viewer/orbit_camera.h"
#include "gpu_renderer/viewer/screenshot.h"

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
    void draw_frame(int width, int height);
    int32_t print_pick(int x, int y);
    void update_title(double fps);
    static ViewerApp& of(GLFWwindow* w) { return *static_cast<ViewerApp*>(glfwGetWindowUserPointer(w)); }
    void on_button(int button, int action);
    void on_cursor(double x, double y);
    void on_key(int key, int action);
    void framebuffer_pixel(double x, double y, int& px, int& py) const;
    void reset_camera(int width, int height);

    const ViewOptions& options_;
    const ModelLoader& load_;
    GlfwWindow window_;
    CsgViewPass pass_;
    GridAxes grid_;
    OrbitCamera camera_;
    FlatScene scene_;
    bool optimized_ = true;
    int32_t highlight_ = -1;
    FileWatch watch_;
    bool loaded_ = false;  // a model is on screen, which a failed reload keeps
    bool left_ = false, right_ = false;
    double last_x_ = 0, last_y_ = 0, dragged_ = 0;
};

bool ViewerApp::load(bool optimize) {
    FlatScene scene;
    Status st = load_(options_.path, optimize, scene);
    // The GPU pass may refuse the scene too (a tree too deep for its stack).
    if (st.ok) st = pass_.set_scene(scene);
    if (!st.ok) {
        // A save that does not parse (or is still being written) replaces nothing on screen.
        std::fprintf(stderr, "csgray view: %s%s\n", st.to_string().c_str(),
                     loaded_ ? " (keeping the last model that loaded)" : "");
        return false;
    }
    loaded_ = true;
    scene_ = std::move(scene);
    optimized_ = optimize;
    double reach = grid_.set_bounds(scene_.bounds);
    camera_.set_scene_sphere(scene_.bounds.empty() ? Vec3{} : scene_.bounds.center(), reach);
    std::printf("csgray view: %s: %zu primitives, tree height %u%s\n", options_.path.c_str(), scene_.primitives.size(),
                scene_.height, optimize ? " (optimized)" : " (as written)");
    std::fflush(stdout);
    return true;
}

void ViewerApp::draw_frame(int width, int height) {
    glViewport(0, 0, width, height);  // follows window resizes
    // The look's background (its top colour: a gradient is render's only), depth cleared to the far plane.
    const Rgb8 bg = options_.look.background;
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    double n = 0, f = 0;
    camera_.depth_range(n, f);
    // The perspective matrix's z row, the same one view_projection() uses for the grid.
    pass_.draw(camera_.camera(), width, height, highlight_, float((f + n) / (n - f)), float(2 * f * n / (n - f)));
    grid_.draw(camera_.view_projection(width, height));
}

int32_t ViewerApp::print_pick(int x, int y) {
    PickResult p = pass_.pick(x, y);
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

void ViewerApp::on_key(int key, int action) {
    if (action != GLFW_PRESS) return;
    int fw = 1, fh = 1;
    glfwGetFramebufferSize(window_.handle(), &fw, &fh);
    if (key == GLFW_KEY_F) camera_.fit(scene_.bounds, fw, fh);
    if (key == GLFW_KEY_R) reset_camera(fw, fh);
    if (key == GLFW_KEY_O) load(!optimized_);  // on failure the current tree stays
    if (key == GLFW_KEY_Q || key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
}

int ViewerApp::run() {
    Status st = window_.open(options_.width, options_.height, "csgray view - " + options_.path);
    if (st.ok) st = pass_.init(window_.gl_major(), window_.gl_minor());
    pass_.set_look(options_.look);
    if (st.ok) st = grid_.init();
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
    glfwSetKeyCallback(w, [](GLFWwindow* win, int k, int, int a, int) { of(win).on_key(k, a); });
    // Scripted runs do not wait for vertical sync; interactive ones do not render faster than shown.
    glfwSwapInterval(options_.frames > 0 ? 0 : 1);
    glfwGetCursorPos(w, &last_x_, &last_y_);
    int width = 0, height = 0;
    glfwGetFramebufferSize(w, &width, &height);
    reset_camera(width, height);

    int rc = 0, counted = 0;
    auto since = std::chrono::steady_clock::now();
    const double start_seconds = glfwGetTime();
    for (int frame = 0; !glfwWindowShouldClose(w); ++frame) {
        glfwPollEvents();  // input callbacks run here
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
        if (options_.motion) {
            double seconds = options_.frames > 0 ? frame / 30.0 : glfwGetTime() - start_seconds;
            std::vector<Affine> placements;
            ObjectLevel level;
            Status st = options_.motion(seconds, placements);
            if (st.ok) st = build_object_level(scene_, placements, level);
            if (st.ok) st = pass_.set_objects(level);
            if (!st.ok) {
                std::fprintf(stderr, "csgray view: %s\n", st.to_string().c_str());
                return 1;
            }
        }
        draw_frame(width, height);
        if (frame == 0 && !options_.picks.empty()) {
            for (auto [x, y] : options_.picks)
                if (int32_t id = print_pick(x, y); id >= 0) highlight_ = id;  // the last primitive hit
            draw_frame(width, height);  // so even a one-frame screenshot shows the highlight
        }
        bool last = options_.frames > 0 && frame + 1 >= options_.frames;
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
        double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
        if (secs >= 0.5 || last) {
            update_title(counted / secs);
            counted = 0;
            since = std::chrono::steady_clock::now();
        }
        if (last) break;
    }
    return rc;
}

}  // namespace

int run_viewer(const ViewOptions& options, const ModelLoader& load) {
    ViewerApp app(options, load);
    return app.run();
}

}  // namespace csgray::viewer
