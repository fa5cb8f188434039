// What every command shares: how a failure and the load's warnings are printed, the model flags
// (--fidelity, --openscad, -D, the limits), and the choice flags written from the pipeline's tables.
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli/exit_codes.h"
#include "core/limits.h"
#include "core/status.h"
#include "pipeline/model.h"

namespace csgray::cli {

// State the top-level flags fill before a command runs (the limits fall through to every command).
struct CliContext {
    Limits limits;
};

// --force of every command that writes files: the output rule of core/output_target.h.
inline constexpr const char* kForceHelp =
    "Replace an existing output file (never an input); without it csgray refuses to write over a file";

// Prints "csgray: file:line:col: message" and gives kExitFailure.
int fail(const Status& st);

// The same for a fault of the command line itself (a malformed --size, flags that exclude each
// other): gives kExitUsage.
int usage_error(const Status& st);

// "csgray: warning: file:line:col: message" for each.
void print_diagnostics(const Diagnostics& diagnostics);

// The limit flags on the top-level app; they fall through, so `csgray render big.csg --max-nodes N`
// works as well as `csgray --max-nodes N render big.csg`. Add before the commands.
void add_limits_options(CLI::App& app, Limits& limits);

// --fidelity, and for .scad input --openscad PATH and -D name=value, bound to `load`.
// `fidelity_help` replaces the --fidelity text when not empty.
void add_model_options(CLI::App& cmd, pipeline::LoadOptions& load, const std::string& fidelity_help = {});

// Help text for the positional model argument: every input format, plus the paper scenes where
// the command generates them.
std::string model_argument_help(bool paper_scenes);

// A validator that accepts exactly `choices` and shows them plainly ("one of: a, b, c").
CLI::Validator one_of(const std::vector<std::string>& choices);

// --renderer NAME over the backend registry; `help_lead` starts the text.
void add_renderer_option(CLI::App& cmd, std::string& name, const std::string& help_lead = "Backend");

// "cpu: ...; oracle: ...": each backend with its summary, for help.
std::string backends_help();

}  // namespace csgray::cli
