// `csgray bench SCENE...`: load, optimize, build, warm up, then N frames on a camera orbit;
// one table row per scene (or JSON). Speed lives here, never in timed unit tests.
#pragma once
#include <CLI/CLI.hpp>

#include "core/limits.h"

namespace csgray::cli {

// `limits` (the --max-* flags, filled by the time the command runs) goes to the readers.
void add_bench_command(CLI::App& app, const Limits& limits);

}  // namespace csgray::cli
