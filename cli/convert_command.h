// `csgray convert IN OUT [--force] [--to FORMAT]`: between .scad/.csg, .FCStd, the native formats
// (.csgb, .json) and the write-only ones (.pov); formats by extension unless --to names one.
// Never overwrites IN (compared as files: the same inode under any name or link), refuses an
// existing OUT without --force, and writes atomically, so a failed conversion leaves no file.
#pragma once
#include <CLI/CLI.hpp>

#include "cli/command_support.h"

namespace csgray::cli {

void add_convert_command(CLI::App& app, const CliContext& context);

}  // namespace csgray::cli
