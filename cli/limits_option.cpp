#include "cli/limits_option.h"

namespace csgray::cli {

void add_limits_options(CLI::App& app, Limits& limits) {
    // Inherited by every subcommand added later: their unknown flags are tried on `app`.
    app.fallthrough();
    auto add = [&](const char* name, uint64_t& value, const char* what) {
        app.add_option(name, value, what)->check(CLI::Range(uint64_t(1), UINT64_MAX))->capture_default_str()->group("Limits");
    };
    add("--max-file-bytes", limits.file_bytes, "Largest input file read, in bytes");
    add("--max-nodes", limits.nodes, "Most tree nodes (operations and primitives) in one model");
    add("--max-depth", limits.depth, "Deepest nesting of operations in one model");
    add("--max-zip-entry-bytes", limits.zip_entry_bytes, "Largest uncompressed entry read from a .FCStd zip");
    add("--max-zip-total-bytes", limits.zip_total_bytes, "Most uncompressed bytes read from one .FCStd zip");
    add("--max-triangles", limits.mesh_triangles, "Most triangles in one mesh or tessellation");
}

}  // namespace csgray::cli
