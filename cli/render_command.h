// `csgray render INPUT -o OUT.png`: one frame through a chosen backend, plus optional AOVs.
#pragma once
#include <CLI/CLI.hpp>

#include "cli/command_support.h"

namespace csgray::cli {

void add_render_command(CLI::App& app, const CliContext& context);

}  // namespace csgray::cli
