// What csgray must undo if it is stopped part-way (SIGINT, SIGTERM, SIGHUP; core/signals.h):
// temporary files (an atomic write's `.NAME.tmp-*`), scratch folders (`csgray-scad-*`) and the
// process groups of running child programs. Each is registered while it exists and unregistered
// once it is gone or published, so a stop removes exactly what this process still owns.
//
// The registry is a mutex-guarded list, not an async-signal-safe one: it is read only by the
// signal thread of core/signals.cpp (an ordinary thread, signals being blocked everywhere else),
// never from inside a signal handler.
#pragma once
#include <sys/types.h>

#include <string>

namespace csgray::cleanup {

void add_file(const std::string& path);
void remove_file(const std::string& path);
void add_folder(const std::string& path);  // removed with everything in it
void remove_folder(const std::string& path);
// A child's process group (its pid, the child having called setpgid(0, 0)): killed with SIGKILL.
void add_child_group(pid_t pgid);
void remove_child_group(pid_t pgid);

// Kills every registered group, then removes every registered file and folder, and forgets
// them. Holding the registry's lock while `then_exit` >= 0 and exiting with that status from
// under it, so that no other thread can register (or start) anything after the sweep.
void run_all(int then_exit = -1);

// How many entries are registered: for tests.
size_t registered_count();

}  // namespace csgray::cleanup
