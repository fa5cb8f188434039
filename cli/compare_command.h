// `csgray compare INPUT`: one model through several renderers (or two versions of a model
// through one, with --against), per-pixel agreement judged against documented tolerances
// (docs/compare.md), and a report folder with report.json and index.html.
#pragma once
#include <CLI/CLI.hpp>

#include "core/limits.h"

namespace csgray::cli {

// `limits` (the --max-* flags, filled by the time the command runs) goes to the readers.
void add_compare_command(CLI::App& app, const Limits& limits);

}  // namespace csgray::cli
