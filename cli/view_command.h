// `csgray view FILE`: the interactive GPU viewer (gpu_renderer/viewer/) on a model the CLI loads.
#pragma once
#include <CLI/CLI.hpp>

#include "core/limits.h"

namespace csgray::cli {

// `limits` (the --max-* flags, filled by the time the command runs) goes to the readers.
void add_view_command(CLI::App& app, const Limits& limits);

}  // namespace csgray::cli
