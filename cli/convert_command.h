// `csgray convert IN OUT [--force] [--to FORMAT]`: between .scad/.csg, .FCStd, the native formats
// (.csgb, .json) and the write-only ones (.pov); formats by extension unless --to names one.
// Never overwrites IN (compared as files: the same inode under any name or link), refuses an
// existing OUT without --force, and writes atomically, so a failed conversion leaves no file.
#pragma once
#include <CLI/CLI.hpp>

#include "core/limits.h"

namespace csgray::cli {

// `limits` (the --max-* flags, filled by the time the command runs) goes to the readers.
void add_convert_command(CLI::App& app, const Limits& limits);

}  // namespace csgray::cli
