// `csgray info FILE`: what the tree looks like before and after the optimizer.
#pragma once
#include <CLI/CLI.hpp>

#include "cli/command_support.h"

namespace csgray::cli {

void add_info_command(CLI::App& app, const CliContext& context);

}  // namespace csgray::cli
