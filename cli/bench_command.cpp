#include "cli/bench_command.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command_support.h"
#include "cli/peak_memory.h"
#include "cli/vector_option.h"
#include "core/camera.h"
#include "core/render_frame.h"
#include "gpu_renderer/gpu_frame_tracer.h"
#include "pipeline/backends.h"
#include "pipeline/paper_scenes.h"

namespace csgray::cli {

namespace {

struct BenchArgs {
    std::vector<std::string> scenes;
    std::string renderer = "cpu", size = "1280x720";
    int frames = 10, warmup = 1, threads = 0;
    bool no_optimize = false, json = false, animate = false;
    double seconds_per_frame = 60;  // simulated time between frames with --animate
    pipeline::LoadOptions load;     // --fidelity, --openscad, -D
};

// How a frame reaches the tracer. "batch": FrameRenderer makes the rays, Renderer::trace traces
// them (for the GPU: rays uploaded, hits read back, shaded on the CPU). "on-device": the GPU makes,
// traces and shades the rays and one image comes back (GpuFrameTracer).
constexpr const char* kBatchPath = "batch";
constexpr const char* kOnDevicePath = "on-device";

struct Row {
    std::string scene, renderer, path = kBatchPath;
    size_t primitives = 0;
    uint32_t height = 0;
    double load_s = 0, optimize_s = 0, build_s = 0, median_ms = 0, p90_ms = 0, fps = 0, mrays = 0;
    uint64_t peak_bytes = 0, aborted = 0;  // aborted: unknown on-device (the image build counts nothing)
    double hit_fraction = 0;  // of the last frame's pixels: a blank frame times nothing
    double rebuild_ms = -1;  // median top-level rebuild per frame; < 0 when not animated
};

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The fitted default view, rotated about the vertical axis through the model's center.
Camera orbit(const Camera& base, double angle) {
    Camera c = base;
    Vec3 d = base.eye - base.target;
    double ca = std::cos(angle), sa = std::sin(angle);
    c.eye = base.target + Vec3{ca * d.x - sa * d.y, sa * d.x + ca * d.y, d.z};
    return c;
}

// Warm-up frames, then a.frames timed frames on the orbit (objects moved first with --animate);
// fills the row's frame times and Mrays/s.
template <class Move, class Draw>
Status time_orbit(const BenchArgs& a, const pipeline::Model& model, const Camera& base, Move move, Draw draw,
                  TraceStats& stats, Row& row) {
    TraceStats warm;
    for (int i = 0; i < a.warmup; ++i)
        if (Status st = draw(base, warm); !st.ok) return st;
    std::vector<double> ms, rebuild;
    for (int i = 0; i < a.frames; ++i) {
        Camera cam = orbit(base, 2 * M_PI * i / std::max(1, a.frames));
        auto tf = std::chrono::steady_clock::now();
        if (a.animate) {
            // The satellites move, the top-level BVH over them is rebuilt: part of the frame.
            auto motion = pipeline::satellite_motion(model.satellites, model.scene.objects.size(), (i + 1) * a.seconds_per_frame);
            if (Status st = move(motion); !st.ok) return st;
            rebuild.push_back(seconds_since(tf) * 1e3);
        }
        if (Status st = draw(cam, stats); !st.ok) return st;
        ms.push_back(seconds_since(tf) * 1e3);
        std::fprintf(stderr, "bench: %s frame %d/%d %.1f ms\n", row.path.c_str(), i + 1, a.frames, ms.back());
    }
    if (!rebuild.empty()) {
        std::sort(rebuild.begin(), rebuild.end());
        row.rebuild_ms = rebuild[rebuild.size() / 2];
    }
    std::sort(ms.begin(), ms.end());
    row.median_ms = ms[ms.size() / 2];
    row.p90_ms = ms[std::min(ms.size() - 1, size_t(std::ceil(0.9 * ms.size())) - 1)];
    row.fps = 1e3 / row.median_ms;
    row.mrays = stats.seconds > 0 ? stats.rays / stats.seconds / 1e6 : 0;
    return Status::success();
}

// The GPU's on-device path on the model the batch row loaded: same camera orbit, same look.
Status bench_on_device(const BenchArgs& a, const pipeline::Model& model, int w, int h, Row& row) {
    reset_peak_resident();
    row.path = kOnDevicePath;
    std::fprintf(stderr, "bench: building the gpu on-device frame tracer\n");
    auto t1 = std::chrono::steady_clock::now();
    RendererOptions options;
    options.threads = a.threads;
    std::unique_ptr<GpuFrameTracer> tracer;
    if (Status st = GpuFrameTracer::create(model.scene, options, tracer); !st.ok) return st;
    row.build_s = seconds_since(t1);
    Camera base = fit_camera(model.scene.bounds, w, h);
    DeviceImage image;
    TraceStats stats;
    auto move = [&](const auto& motion) { return tracer->set_object_transforms(motion); };
    auto draw = [&](const Camera& cam, TraceStats& s) { return tracer->render(cam, w, h, Look{}, image, s); };
    if (Status st = time_orbit(a, model, base, move, draw, stats, row); !st.ok) return st;
    row.hit_fraction = image.hit_fraction();
    row.peak_bytes = peak_resident_bytes();
    return Status::success();
}

// One row, two for the GPU: its batch interface, then its on-device path.
Status bench_one(const BenchArgs& a, const CliContext& context, const std::string& path, int w, int h,
                 std::vector<Row>& rows) {
    reset_peak_resident();
    Row row;
    row.scene = path;
    row.renderer = a.renderer;
    const pipeline::Backend* backend = pipeline::find_backend(a.renderer);
    if (!backend) return pipeline::check_backend_name(a.renderer, "--renderer");
    std::fprintf(stderr, "bench: loading %s\n", path.c_str());
    pipeline::LoadOptions load = a.load;
    load.limits = context.limits;
    load.optimize = !a.no_optimize;
    load.flatten.root_operands_as_objects = a.animate;
    pipeline::Model model;
    if (Status st = pipeline::load(path, load, model); !st.ok) return st;
    print_diagnostics(model.diagnostics);
    row.load_s = model.read_seconds;
    row.optimize_s = model.optimize_seconds;
    const bool animate = a.animate;
    if (animate && model.satellites.orbits.empty())
        return Status::error({path}, "--animate needs a satellites scene (satellites-a|b|c)");
    // The flat scene carries all a CSG tracer needs: don't count the tree's memory twice.
    if (!backend->traits.needs_tree()) model.tree = {};
    row.primitives = model.scene.primitives.size();
    row.height = model.scene.height;

    std::fprintf(stderr, "bench: building the %s renderer\n", a.renderer.c_str());
    auto t1 = std::chrono::steady_clock::now();
    pipeline::BackendOptions options;
    options.renderer.threads = a.threads;
    options.openscad = a.load.openscad;
    Diagnostics backend_diagnostics;
    options.diagnostics = &backend_diagnostics;
    std::unique_ptr<Renderer> renderer;
    Status created = backend->create(model, options, renderer);
    print_diagnostics(backend_diagnostics);
    if (!created.ok) return created;
    row.build_s = seconds_since(t1);
    const FlatScene& scene = pipeline::traced_scene(*backend, model);

    Camera base = fit_camera(scene.bounds, w, h);
    FrameRenderer frames;
    TraceStats stats;
    auto move = [&](const auto& motion) { return renderer->set_object_transforms(motion); };
    auto draw = [&](const Camera& cam, TraceStats& s) { return frames.render(*renderer, scene, cam, w, h, s); };
    if (Status st = time_orbit(a, model, base, move, draw, stats, row); !st.ok) return st;
    row.aborted = stats.aborted;
    const Frame& last = frames.frame();
    size_t hits = 0;
    for (float d : last.depth) hits += std::isfinite(d);
    row.hit_fraction = last.depth.empty() ? 0 : double(hits) / double(last.depth.size());
    row.peak_bytes = peak_resident_bytes();
    rows.push_back(row);
    if (a.renderer != "gpu") return Status::success();
    // The batch renderer's device buffers and FrameRenderer's (~130 MB of rays and hits at
    // 1280x720) go first: the on-device row's memory and device are its own.
    renderer.reset();
    frames = FrameRenderer{};
    Row device_row = row;
    device_row.rebuild_ms = -1;
    if (Status st = bench_on_device(a, model, w, h, device_row); !st.ok) return st;
    rows.push_back(device_row);
    return Status::success();
}

int run_bench(const BenchArgs& a, const CliContext& context) {
    int w = 0, h = 0;
    if (Status st = parse_size_option("--size", a.size, w, h); !st.ok) return usage_error(st);
    if (a.frames < 1) return usage_error(Status::error({}, "--frames must be at least 1"));
    // Before anything is loaded or built: a CGAL evaluation can take minutes.
    if (const pipeline::Backend* b = pipeline::find_backend(a.renderer); a.animate && b && !b->traits.moves_objects)
        return usage_error(Status::error({}, "--animate needs a renderer that moves objects (cpu or gpu), not " + a.renderer));
    std::vector<Row> rows;
    for (const std::string& path : a.scenes) {
        if (Status st = bench_one(a, context, path, w, h, rows); !st.ok) return fail(st);
    }
    if (a.json) {
        nlohmann::json out = nlohmann::json::array();
        for (const Row& r : rows)
            out.push_back({{"scene", r.scene}, {"renderer", r.renderer}, {"path", r.path}, {"optimized", !a.no_optimize},
                           {"size", a.size}, {"frames", a.frames}, {"primitives", r.primitives},
                           {"height", r.height}, {"load_s", r.load_s}, {"optimize_s", r.optimize_s},
                           {"build_s", r.build_s}, {"median_ms", r.median_ms}, {"p90_ms", r.p90_ms},
                           {"fps", r.fps}, {"mrays_per_s", r.mrays}, {"peak_bytes", r.peak_bytes},
                           {"aborted_rays", r.path == kOnDevicePath ? nlohmann::json() : nlohmann::json(r.aborted)},
                           {"hit_fraction", r.hit_fraction}, {"animated", r.rebuild_ms >= 0},
                           {"rebuild_ms", r.rebuild_ms >= 0 ? nlohmann::json(r.rebuild_ms) : nlohmann::json()}});
        std::printf("%s\n", out.dump(2).c_str());
        return kExitOk;
    }
    std::printf("| scene | primitives | height | renderer | path | optimized | load s | optimize s | build s | median ms | p90 ms | FPS | Mrays/s | peak MB | top-level rebuild ms |\n");
    std::printf("|---|---:|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows) {
        std::string rebuild = r.rebuild_ms >= 0 ? std::to_string(r.rebuild_ms).substr(0, 6) : "-";
        std::printf("| %s | %zu | %u | %s | %s | %s | %.3f | %.3f | %.3f | %.1f | %.1f | %.2f | %.2f | %.0f | %s |\n", r.scene.c_str(),
                    r.primitives, r.height, r.renderer.c_str(), r.path.c_str(), a.no_optimize ? "no" : "yes", r.load_s, r.optimize_s,
                    r.build_s, r.median_ms, r.p90_ms, r.fps, r.mrays, r.peak_bytes / 1048576.0, rebuild.c_str());
    }
    return kExitOk;
}

}  // namespace

void add_bench_command(CLI::App& app, const CliContext& context) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "Frames per second and Mrays/s over a camera orbit, one row per scene (two for --renderer gpu: its batch interface and its on-device path)");
    cmd->add_option("scenes", args->scenes, model_argument_help(true) + "; one or more")->required();
    add_renderer_option(*cmd, args->renderer);
    cmd->add_option("--size", args->size, "Frame size WxH")->capture_default_str();
    cmd->add_option("--frames", args->frames, "Timed frames (the camera orbits once over them)")->capture_default_str();
    cmd->add_option("--warmup", args->warmup, "Untimed frames first")->capture_default_str();
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd->add_flag("--no-optimize", args->no_optimize, "Trace the tree as written");
    cmd->add_flag("--json", args->json, "Print JSON instead of a table");
    add_model_options(*cmd, args->load);
    cmd->add_flag("--animate", args->animate,
                  "Satellites orbit: every frame moves them and rebuilds the top-level BVH (timed per frame)");
    cmd->add_option("--seconds-per-frame", args->seconds_per_frame, "Simulated seconds between --animate frames")
        ->capture_default_str();
    cmd->callback([args, &context] { throw CLI::RuntimeError(run_bench(*args, context)); });
}

}  // namespace csgray::cli
