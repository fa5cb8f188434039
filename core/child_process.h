// Running another program (openscad, freecadcmd) the way every caller here needs it: no shell
// (arguments need no quoting), stdin from /dev/null, stdout and stderr into files rather than
// pipes (a chatty child never blocks on a full pipe), extra environment variables, and a
// deadline after which the child is killed. The outcome says which of those happened, so each
// caller can word its own error (install hints, the file it was working on).
//
// No child outlives csgray: each runs in its own process group, which is killed (SIGKILL) on the
// timeout, after the child exits (whatever it left running in the background), and when csgray
// is stopped by a signal (core/signals.h, core/cleanup_registry.h); PR_SET_PDEATHSIG kills the
// child itself when csgray dies by kill -9. Started with fork + exec (posix_spawn cannot set the
// death signal), with only async-signal-safe calls between the two.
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
        TimedOut,   // killed, with its process group, after timeout_seconds
        NotFound,   // the program does not exist or cannot be executed
        SpawnFailed,  // fork failed, its output files could not be opened, or waiting for it failed
    };
    Outcome outcome = Outcome::SpawnFailed;
    int exit_code = -1;
    std::string error;  // strerror text for NotFound / SpawnFailed
    double seconds = 0;
};

ChildResult run_child(const ChildProcess& child);

}  // namespace csgray
