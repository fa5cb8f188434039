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
#include <sys/types.h>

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

// The same guarantees for code that forks without exec (the BRep worker of
// importers/freecad/brep_isolation.cpp), in three calls:
//
// In the child, first thing after fork(): a process group of its own, PR_SET_PDEATHSIG(SIGKILL)
// and an empty signal mask (csgray blocks SIGINT/SIGTERM/SIGHUP for its signal thread). Only
// async-signal-safe calls. False when `parent` (getpid() before the fork) is already gone: then
// the child should _exit at once.
bool enter_own_group(pid_t parent);
// In the parent, right after fork(): the group set from this side too (whichever runs first),
// and registered, so a stop by a signal kills it (core/cleanup_registry.h).
void adopt_child_group(pid_t child);
// In the parent, to end it: the whole group killed (SIGKILL) and unregistered. Call it while the
// child runs or is a zombie, not after reaping it (its pid, the group's id, could be reused).
void kill_child_group(pid_t child);
// In the parent, after reaping a child that ended by itself: unregistered only.
void forget_child_group(pid_t child);

}  // namespace csgray
