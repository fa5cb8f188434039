#include "pipeline/model.h"

#include <chrono>
#include <filesystem>

#include "optimizer/one_shot.h"
#include "pipeline/input_formats.h"
#include "pipeline/paper_scenes.h"

namespace csgray::pipeline {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void build_scene(const LoadOptions& options, Model& m) {
    auto t0 = std::chrono::steady_clock::now();
    m.optimized = options.optimize;
    if (options.optimize && options.one_shot_pixels > 0) {
        optimizer::OneShotDecision d = optimizer::decide_one_shot(m.tree, options.one_shot_pixels);
        m.optimized = d.optimize;
        m.optimize_decision = d.why;
    }
    m.scene = m.optimized ? optimizer::optimize(m.tree, &m.optimize_report, options.flatten, options.optimizer)
                               : flatten(m.tree, options.flatten);
    m.optimize_seconds = seconds_since(t0);
}

void add_overlays(std::vector<OverlayTree>& trees, const Model& owner, Model& m) {
    for (OverlayTree& o : trees) {
        auto overlay = std::make_shared<Model>();
        overlay->path = owner.path;
        overlay->format = owner.format;
        overlay->limits = owner.limits;
        overlay->tree = std::move(o.tree);
        overlay->scene = flatten(overlay->tree);
        m.overlays.push_back({o.kind, std::move(overlay)});
    }
}

}  // namespace

const FlatScene& Model::as_written() const {
    if (!optimized) return scene;
    if (!as_written_) as_written_ = std::make_shared<const FlatScene>(flatten(tree));
    return *as_written_;
}

Status load_tree(const std::string& path, const LoadOptions& options, Tree& tree, Diagnostics& diagnostics,
                 std::vector<OverlayTree>* overlays) {
    const InputFormat* format = input_format_for(path);
    if (!format) {
        std::string ext = std::filesystem::path(path).extension().string();
        return Status::error({path}, "unsupported input format '" + ext + "' (supported: " + input_extensions_text() + ")");
    }
    return format->read(path, options, tree, diagnostics, overlays);
}

Status model_from_tree(Tree tree, const std::string& name, const LoadOptions& options, Model& out) {
    out = Model{};
    out.path = name;
    out.format = "memory";
    out.limits = options.limits;
    out.tree = std::move(tree);
    build_scene(options, out);
    return Status::success();
}

Status load(const std::string& path, const LoadOptions& options, Model& out) {
    out = Model{};
    out.path = path;
    out.limits = options.limits;
    auto t0 = std::chrono::steady_clock::now();
    std::error_code ec;
    PaperSceneName paper;
    std::vector<OverlayTree> overlays;
    if (names_paper_scene(path, paper)) {
        scenes::GeneratedScene generated;
        if (Status st = scenes::generate_scene(paper.family, paper.variant, options.scene_seed, generated); !st.ok) return st;
        out.format = "paper scene";
        out.tree = std::move(generated.tree);
        out.satellites = std::move(generated.satellites);
    } else {
        const InputFormat* format = input_format_for(path);
        if (!format && !std::filesystem::exists(path, ec))
            return Status::error({path}, "no such file (nor one of the paper's scenes " + paper_scene_names_text() + ")");
        if (format) out.format = format->name;
        if (Status st = load_tree(path, options, out.tree, out.diagnostics, options.overlays ? &overlays : nullptr); !st.ok)
            return st;
    }
    out.read_seconds = seconds_since(t0);
    build_scene(options, out);
    add_overlays(overlays, out, out);
    return Status::success();
}

}  // namespace csgray::pipeline
