// The limits flags (--max-file-bytes, --max-nodes, --max-depth, --max-zip-entry-bytes,
// --max-zip-total-bytes, --max-triangles), accepted by every command, that fill a core/limits.h
// Limits the commands hand to the readers.
#pragma once
#include <CLI/CLI.hpp>

#include "core/limits.h"

namespace csgray::cli {

// Adds the flags to the top-level `app`, before its subcommands are added: they are made to fall
// through to it, so `csgray render big.csg --max-nodes 1e8` works as well as
// `csgray --max-nodes 1e8 render big.csg`. The flags are bound to `limits` (which must outlive
// the parse), so it holds their values once parsing completes, before any command runs.
void add_limits_options(CLI::App& app, Limits& limits);

}  // namespace csgray::cli
