// The shared `--openscad PATH` and `-D name=value` options for .scad input (render, info, view;
// convert may add them too): one definition, so the flags read and behave the same everywhere.
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csgray::cli {

// Adds `--openscad PATH` (written to `program`) and repeatable `-D name=value` (to `defines`).
void add_scad_options(CLI::App& cmd, std::string& program, std::vector<std::string>& defines);

}  // namespace csgray::cli
