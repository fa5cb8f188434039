// `csgray bench SCENE...`: load, optimize, build, warm up, then N frames on a camera orbit;
// one table row per scene (or JSON); for --renderer gpu two, the batch interface and the on-device
// path (gpu_renderer/gpu_frame_tracer.h). Speed lives here, never in timed unit tests.
#pragma once
#include <CLI/CLI.hpp>

#include "cli/command_support.h"

namespace csgray::cli {

void add_bench_command(CLI::App& app, const CliContext& context);

}  // namespace csgray::cli
