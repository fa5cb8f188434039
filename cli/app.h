// The csgray command line: every command registered on one CLI11 app, parsed, run, and its
// outcome mapped to the exit-code table (cli/exit_codes.h).
#pragma once
#include <string>
#include <vector>

namespace csgray::cli {

// The commands, in the order help lists them.
const std::vector<std::string>& command_names();

// "render" for "rendr": the nearest command name within two edits; empty when none is that close.
std::string nearest_command(const std::string& typed);

int run(int argc, char** argv);

}  // namespace csgray::cli
