// SIGINT, SIGTERM and SIGHUP stop csgray cleanly: registered temporaries and scratch folders
// are removed and registered child process groups killed (core/cleanup_registry.h), then csgray
// exits with 128 + the signal (130, 143, 129), as a shell reports a process that a signal ended.
//
// How: the three signals are blocked in every thread, and one thread waits for them with
// sigwait(). The cleanup then runs as ordinary code (a mutex, std::filesystem, malloc), which a
// signal handler could not do safely; and no system call anywhere is interrupted by EINTR.
// Children get their signal mask reset before exec (core/child_process.cpp).
#pragma once

namespace csgray {

// Call first in main(), before any thread exists: threads inherit the blocked mask from their
// creator, and one started earlier would take the signal itself (the default action, no cleanup).
void stop_cleanly_on_signals();

}  // namespace csgray
