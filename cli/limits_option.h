// The limits flags (--max-file-bytes, --max-nodes, --max-depth, --max-zip-entry-bytes,
// --max-zip-total-bytes, --max-triangles), accepted by every command, that change core/limits.h.
#pragma once
#include <CLI/CLI.hpp>

namespace csgray::cli {

// Adds the flags to the top-level `app`, before its subcommands are added: they are made to fall
// through to it, so `csgray render big.csg --max-nodes 1e8` works as well as
// `csgray --max-nodes 1e8 render big.csg`. The limits are installed once parsing completes,
// before any command runs.
void add_limits_options(CLI::App& app);

}  // namespace csgray::cli
