#include "cli/scene_command.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "pipeline/save_model.h"
#include "cli/vector_option.h"
#include "core/flatten.h"
#include "scenes/scenes.h"

namespace csgray::cli {

namespace {

struct SceneArgs {
    std::string family, variant = "a", output, size = "800x600", format;
    uint64_t seed = scenes::kDefaultSeed;
    bool stats = false;
    bool force = false;
};

int run_scene(const SceneArgs& a, const CliContext& context) {
    pipeline::SaveOptions save;
    save.limits = context.limits;
    if (Status st = parse_size_option("--size", a.size, save.width, save.height); !st.ok) return usage_error(st);
    if (Status st = pipeline::check_save_format(a.output, a.format); !st.ok) return usage_error(st);
    save.format = a.format;
    save.output.force = a.force;
    if (Status st = pipeline::check_save_target(a.output, save); !st.ok) return fail(st);
    const auto start = std::chrono::steady_clock::now();
    scenes::GeneratedScene scene;
    if (Status st = scenes::generate_scene(a.family, std::string_view(a.variant), a.seed, scene); !st.ok) return fail(st);
    const double generate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    save.source_name = scene.label + " (seed " + std::to_string(a.seed) + ")";
    if (Status st = pipeline::save_model(a.output, scene.tree, save); !st.ok) return fail(st);
    // With the scene on standard output, the summary goes beside the messages instead.
    FILE* report = is_stdout_path(a.output) ? stderr : stdout;
    std::fprintf(report, "%s: %zu primitives, %zu nodes -> %s\n", save.source_name.c_str(), scene.tree.primitives.size(),
                 scene.tree.nodes.size(), a.output.c_str());
    if (a.stats) {
        std::fprintf(report, "binary height   %u (before optimization)\n", flatten(scene.tree).height);
        std::fprintf(report, "generate ms     %.1f\n", generate_s * 1e3);
    }
    return kExitOk;
}

}  // namespace

void add_scene_command(CLI::App& app, const CliContext& context) {
    auto args = std::make_shared<SceneArgs>();
    CLI::App* cmd = app.add_subcommand("scene", "Generate one of the paper's test scenes (City, Cheese, Satellites)");
    cmd->add_option("scene", args->family, "Scene: city, cheese or satellites")
        ->required()
        ->check(CLI::IsMember({"city", "cheese", "satellites"}));
    cmd->add_option("--variant", args->variant,
                    "Size variant a, b or c (the paper's Table 2); for cheese also 'dense': 8,000 holes whose "
                    "volumes add up to twice the block's, no board; a stress scene, not the paper's ("
                    "scenes/README.md; a camera that fills the frame: --eye 40,10,95 --target 40,25,18)")
        ->capture_default_str()
        ->check(CLI::IsMember({"a", "b", "c", "dense"}));
    cmd->add_option("-o,--output", args->output,
                    "Output file, its format by extension (" + pipeline::save_extensions_text() +
                        "), or - for standard output with --to and a text format")
        ->required();
    cmd->add_option("--to", args->format, "Output format regardless of the extension (" + pipeline::save_formats_help() + ")");
    cmd->add_option("--seed", args->seed, "Random seed; the same seed gives the same scene")->capture_default_str();
    cmd->add_option("--size", args->size, "Image size WxH the .pov camera is fitted for")->capture_default_str();
    cmd->add_flag("--stats", args->stats, "Also print the binary tree height before optimization");
    cmd->add_flag("--force", args->force, kForceHelp);
    cmd->callback([args, &context] { throw CLI::RuntimeError(run_scene(*args, context)); });
}

}  // namespace csgray::cli
