// `csgray render INPUT -o OUT.png`: one frame through a chosen backend, plus optional AOVs.
#pragma once
#include <CLI/CLI.hpp>

#include "core/limits.h"

namespace csgray::cli {

// `limits` (the --max-* flags, filled by the time the command runs) goes to the readers.
void add_render_command(CLI::App& app, const Limits& limits);

}  // namespace csgray::cli
