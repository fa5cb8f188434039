// `csgray view FILE`: the interactive GPU viewer (gpu_renderer/viewer/) on a model the CLI loads.
#pragma once
#include <CLI/CLI.hpp>

#include "cli/command_support.h"

namespace csgray::cli {

void add_view_command(CLI::App& app, const CliContext& context);

}  // namespace csgray::cli
