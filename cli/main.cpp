// csgray: ray-trace OpenSCAD and FreeCAD CSG trees directly, without meshing.
#include <cstdio>
#include <exception>
#include <new>

#include "cli/app.h"
#include "cli/exit_codes.h"
#include "core/cleanup_registry.h"
#include "core/signals.h"

namespace {

int run_guarded(int argc, char** argv) {
    try {
        return csgray::cli::run(argc, argv);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "csgray: out of memory (a smaller --size, or a smaller model)\n");
        return csgray::cli::kExitFailure;
    } catch (const std::exception& e) {
        // A library's failure (Embree, TBB) becomes a message, not a core dump.
        std::fprintf(stderr, "csgray: %s\n", e.what());
        return csgray::cli::kExitFailure;
    }
}

}  // namespace

int main(int argc, char** argv) {
    // Before anything starts a thread (TBB, Embree, GL drivers): see core/signals.h.
    csgray::stop_cleanly_on_signals();
    const int rc = run_guarded(argc, argv);
    // Whatever is still registered (a worker process, a folder a failure path did not reach)
    // does not outlive csgray either.
    csgray::cleanup::run_all();
    return rc;
}
