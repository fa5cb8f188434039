// One exit-code table for every command, as grep and diff use theirs; README's table is checked
// against this one by a test.
#pragma once
#include <vector>

namespace csgray::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitDiffer = 1,   // compare: some pair of renders differs beyond its tolerance
    kExitFailure = 2,  // the work could not be done: bad input, a backend that cannot run, an output not written
    kExitUsage = 3,    // the command line is wrong: unknown command or flag, bad value, missing argument
};

struct ExitCodeRow {
    int code;
    const char* meaning;
};

const std::vector<ExitCodeRow>& exit_code_table();

}  // namespace csgray::cli
