// csgray: ray-trace OpenSCAD and FreeCAD CSG trees directly, without meshing.
#include <cstdio>
#include <exception>
#include <new>

#include "cli/app.h"
#include "cli/exit_codes.h"

int main(int argc, char** argv) {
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
