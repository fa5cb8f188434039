#include "core/signals.h"

#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <cstring>
#include <thread>

#include "core/cleanup_registry.h"

namespace csgray {

void stop_cleanly_on_signals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;
    std::thread([set] {
        int sig = 0;
        while (sigwait(&set, &sig) != 0) {
        }
        std::fprintf(stderr, "csgray: stopped by %s; its temporary files and child programs are cleaned up\n",
                     sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP");
        cleanup::run_all(128 + sig);
    }).detach();
}

}  // namespace csgray
