#include "cli/bench_command.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/fidelity_option.h"
#include "cli/load_model.h"
#include "cli/paper_scene.h"
#include "cli/peak_memory.h"
#include "cli/renderer_factory.h"
#include "cli/vector_option.h"
#include "core/camera.h"
#include "core/flatten.h"
#include "core/render_frame.h"
#include "scenes/scenes.h"

namespace csgray::cli {

namespace {

struct BenchArgs {
    Limits limits;  // the --max-* flags
    std::vector<std::string> scenes;
    std::string renderer = "cpu", size = "1280x720";
    int frames = 10, warmup = 1, threads = 0;
    bool no_optimize = false, json = false, animate = false;
    double seconds_per_frame = 60;  // simulated time between frames with --animate
    openscad::Fidelity fidelity = openscad::Fidelity::Smooth;
};

struct Row {
    std::string scene, renderer;
    size_t primitives = 0;
    uint32_t height = 0;
    double load_s = 0, optimize_s = 0, build_s = 0, median_ms = 0, p90_ms = 0, fps = 0, mrays = 0;
    uint64_t peak_bytes = 0, aborted = 0;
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

Status bench_one(const BenchArgs& a, const std::string& path, int w, int h, Row& row) {
    reset_peak_resident();
    row.scene = path;
    row.renderer = a.renderer;
    auto t0 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "bench: loading %s\n", path.c_str());
    LoadedModel model;
    std::string family;
    char variant = 0;
    scenes::GeneratedScene generated;
    bool paper = !std::filesystem::exists(path) && parse_paper_scene(path, family, variant);
    if (paper) {
        if (Status st = scenes::generate_scene(family, variant, scenes::kDefaultSeed, generated); !st.ok) return st;
        model.tree = std::move(generated.tree);
    } else if (Status st = load_tree(path, model.tree, &model.warnings, a.limits, {}, a.fidelity); !st.ok) {
        return st;
    }
    row.load_s = seconds_since(t0);
    bool animate = a.animate && !generated.satellites.orbits.empty();
    if (a.animate && !animate) return Status::error({path}, "--animate needs a satellites scene (satellites-a|b|c)");
    auto t_opt = std::chrono::steady_clock::now();
    FlattenOptions flatten_options;
    flatten_options.root_operands_as_objects = animate;
    model.scene = a.no_optimize ? flatten(model.tree, flatten_options)
                                : optimizer::optimize(model.tree, nullptr, flatten_options);
    row.optimize_s = seconds_since(t_opt);
    model.tree = {};  // the flat scene carries all a frame needs; don't count the tree's memory twice
    row.primitives = model.scene.primitives.size();
    row.height = model.scene.height;

    std::fprintf(stderr, "bench: building the %s renderer\n", a.renderer.c_str());
    auto t1 = std::chrono::steady_clock::now();
    RendererOptions ropt;
    ropt.threads = a.threads;
    std::unique_ptr<Renderer> renderer;
    if (Status st = make_renderer(a.renderer, model.scene, ropt, renderer, &model.tree); !st.ok) return st;
    row.build_s = seconds_since(t1);

    Camera base = fit_camera(model.scene.bounds, w, h);
    FrameRenderer frames;
    TraceStats warm;
    for (int i = 0; i < a.warmup; ++i) frames.render(*renderer, model.scene, base, w, h, warm);
    std::vector<double> ms, rebuild;
    TraceStats stats;
    for (int i = 0; i < a.frames; ++i) {
        Camera cam = orbit(base, 2 * M_PI * i / std::max(1, a.frames));
        auto tf = std::chrono::steady_clock::now();
        if (animate) {
            // The satellites move, the top-level BVH over them is rebuilt: part of the frame.
            auto motion = satellite_motion(generated.satellites, model.scene.objects.size(), (i + 1) * a.seconds_per_frame);
            if (Status st = renderer->set_object_transforms(motion); !st.ok) return st;
            rebuild.push_back(seconds_since(tf) * 1e3);
        }
        frames.render(*renderer, model.scene, cam, w, h, stats);
        ms.push_back(seconds_since(tf) * 1e3);
        std::fprintf(stderr, "bench: frame %d/%d %.1f ms\n", i + 1, a.frames, ms.back());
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
    row.aborted = stats.aborted;
    row.peak_bytes = peak_resident_bytes();
    return Status::success();
}

int run_bench(const BenchArgs& a) {
    int w = 0, h = 0;
    if (!parse_size(a.size, w, h)) {
        std::fprintf(stderr, "csgray: --size expects WxH, got '%s'\n", a.size.c_str());
        return 1;
    }
    if (a.frames < 1) {
        std::fprintf(stderr, "csgray: --frames must be at least 1\n");
        return 1;
    }
    std::vector<Row> rows;
    for (const std::string& path : a.scenes) {
        Row row;
        if (Status st = bench_one(a, path, w, h, row); !st.ok) {
            std::fprintf(stderr, "csgray: %s\n", st.to_string().c_str());
            return 1;
        }
        rows.push_back(row);
    }
    if (a.json) {
        nlohmann::json out = nlohmann::json::array();
        for (const Row& r : rows)
            out.push_back({{"scene", r.scene}, {"renderer", r.renderer}, {"optimized", !a.no_optimize},
                           {"size", a.size}, {"frames", a.frames}, {"primitives", r.primitives},
                           {"height", r.height}, {"load_s", r.load_s}, {"optimize_s", r.optimize_s},
                           {"build_s", r.build_s}, {"median_ms", r.median_ms}, {"p90_ms", r.p90_ms},
                           {"fps", r.fps}, {"mrays_per_s", r.mrays}, {"peak_bytes", r.peak_bytes},
                           {"aborted_rays", r.aborted}, {"animated", r.rebuild_ms >= 0},
                           {"rebuild_ms", r.rebuild_ms >= 0 ? nlohmann::json(r.rebuild_ms) : nlohmann::json()}});
        std::printf("%s\n", out.dump(2).c_str());
        return 0;
    }
    std::printf("| scene | primitives | height | renderer | optimized | load s | optimize s | build s | median ms | p90 ms | FPS | Mrays/s | peak MB | top-level rebuild ms |\n");
    std::printf("|---|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows) {
        std::string rebuild = r.rebuild_ms >= 0 ? std::to_string(r.rebuild_ms).substr(0, 6) : "-";
        std::printf("| %s | %zu | %u | %s | %s | %.3f | %.3f | %.3f | %.1f | %.1f | %.2f | %.2f | %.0f | %s |\n", r.scene.c_str(),
                    r.primitives, r.height, r.renderer.c_str(), a.no_optimize ? "no" : "yes", r.load_s, r.optimize_s,
                    r.build_s, r.median_ms, r.p90_ms, r.fps, r.mrays, r.peak_bytes / 1048576.0, rebuild.c_str());
    }
    return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, const Limits& limits) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "Frames per second and Mrays/s over a camera orbit, one row per scene");
    cmd->add_option("scenes", args->scenes,
                    "Model files, or paper scenes generated in memory: city-a .. city-c, cheese-a .. cheese-c, "
                    "satellites-a .. satellites-c")
        ->required();
    cmd->add_option("--renderer", args->renderer, "Backend")->capture_default_str()->check(CLI::IsMember(renderer_names()));
    cmd->add_option("--size", args->size, "Frame size WxH")->capture_default_str();
    cmd->add_option("--frames", args->frames, "Timed frames (the camera orbits once over them)")->capture_default_str();
    cmd->add_option("--warmup", args->warmup, "Untimed frames first")->capture_default_str();
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd->add_flag("--no-optimize", args->no_optimize, "Trace the tree as written");
    cmd->add_flag("--json", args->json, "Print JSON instead of a table");
    add_fidelity_option(*cmd, args->fidelity);
    cmd->add_flag("--animate", args->animate,
                  "Satellites orbit: every frame moves them and rebuilds the top-level BVH (timed per frame)");
    cmd->add_option("--seconds-per-frame", args->seconds_per_frame, "Simulated seconds between --animate frames")
        ->capture_default_str();
    cmd->callback([args, &limits] {
        args->limits = limits;
        throw CLI::RuntimeError(run_bench(*args));
    });
}

}  // namespace csgray::cli
