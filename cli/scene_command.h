// `csgray scene city|cheese|satellites --variant a|b|c -o FILE [--seed N]`: the paper's test
// scenes, written in any format save_model knows.
#pragma once
#include <CLI/CLI.hpp>

#include "cli/command_support.h"

namespace csgray::cli {

void add_scene_command(CLI::App& app, const CliContext& context);

}  // namespace csgray::cli
