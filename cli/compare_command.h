// `csgray compare INPUT`: one model through several renderers (or two versions of a model
// through one, with --against), per-pixel agreement judged against documented tolerances
// (docs/compare.md), and a report folder with report.json and index.html.
#pragma once
#include <CLI/CLI.hpp>

#include "cli/command_support.h"

namespace csgray::cli {

void add_compare_command(CLI::App& app, const CliContext& context);

}  // namespace csgray::cli
