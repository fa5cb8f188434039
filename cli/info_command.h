// `csgray info FILE`: what the tree looks like before and after the optimizer.
#pragma once
#include <CLI/CLI.hpp>

#include "core/limits.h"

namespace csgray::cli {

// `limits` (the --max-* flags, filled by the time the command runs) goes to the readers.
void add_info_command(CLI::App& app, const Limits& limits);

}  // namespace csgray::cli
