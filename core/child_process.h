// Running another program (openscad, freecadcmd) the way every caller here needs it: no shell
// (arguments need no quoting), stdin from /dev/null, stdout and stderr into files rather than
// pipes (a chatty child never blocks on a full pipe), extra environment variables, and a
// deadline after which the child is killed. The outcome says which of those happened, so each
// caller can word its own error (install hints, the file it was working on).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace csgray {

struct ChildProcess {
    std::vector<std::string> argv;  // argv[0] is looked up on PATH unless it contains a '/'
    std::vector<std::pair<std::string, std::string>> environment;  // set (or replaced) in the child
    std::string stdout_path, stderr_path;  // empty: /dev/null; the same path for both appends both
    int timeout_seconds = 120;
};

struct ChildResult {
    enum class Outcome {
        Exited,     // exit_code holds its status
        Killed,     // ended by a signal it did not get from us
        TimedOut,   // killed after timeout_seconds
        NotFound,   // the program does not exist or cannot be executed
        SpawnFailed,
    };
    Outcome outcome = Outcome::SpawnFailed;
    int exit_code = -1;
    std::string error;  // strerror text for NotFound / SpawnFailed
    double seconds = 0;
};

ChildResult run_child(const ChildProcess& child);

}  // namespace csgray
