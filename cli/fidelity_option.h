// The shared `--fidelity smooth|faceted` option of render, info, bench, convert and compare.
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "importers/openscad/csg_reader.h"

namespace csgray::cli {

// Adds `--fidelity smooth|faceted` to `cmd`, writing `out`; its default is `out`'s value as given
// (smooth everywhere but compare). `description` replaces the help text when not empty.
void add_fidelity_option(CLI::App& cmd, openscad::Fidelity& out, const std::string& description = {});

}  // namespace csgray::cli
