// Resource limits for untrusted input: every importer checks sizes and counts against these
// BEFORE allocating for them, so a hostile or broken file (a 30-byte `sphere($fn=1e9)`, a .csgb
// header claiming 2^40 nodes, a zip bomb) fails with a message naming the limit and the flag
// that raises it, instead of exhausting memory. The defaults admit every real model we know of
// (the paper's million-primitive scenes, million-deep trees).
//
// A Limits value is passed down explicitly: the CLI fills one from its flags, and every reader's
// options struct carries one (`limits`), so two reads with different limits never interfere.
#pragma once
#include <cstdint>
#include <string>

#include "core/status.h"

namespace csgray {

struct Limits {
    uint64_t file_bytes = uint64_t(4) << 30;         // one input file (--max-file-bytes)
    uint64_t nodes = uint64_t(1) << 25;              // tree nodes, leaves included (--max-nodes)
    uint64_t depth = uint64_t(1) << 24;              // nesting of operations (--max-depth)
    uint64_t zip_entry_bytes = uint64_t(512) << 20;  // one uncompressed zip entry (--max-zip-entry-bytes)
    uint64_t zip_total_bytes = uint64_t(2) << 30;    // all entries read from one zip (--max-zip-total-bytes)
    uint64_t mesh_triangles = uint64_t(1) << 25;     // faces of one mesh or tessellation (--max-triangles)
};

// Each check returns success when `value` is within its limit in `limits`, else an error located
// at `where` such as "model.csg:3:1: 2000000 nodes exceed the limit of 1000000 (raise it with
// --max-nodes)".
Status check_file_bytes(const Limits& limits, uint64_t bytes, const SourceLocation& where);
Status check_nodes(const Limits& limits, uint64_t nodes, const SourceLocation& where);
Status check_depth(const Limits& limits, uint64_t depth, const SourceLocation& where);
Status check_zip_entry_bytes(const Limits& limits, uint64_t bytes, const SourceLocation& where);
Status check_zip_total_bytes(const Limits& limits, uint64_t bytes, const SourceLocation& where);
Status check_mesh_triangles(const Limits& limits, uint64_t triangles, const SourceLocation& where);

}  // namespace csgray
