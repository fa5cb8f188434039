// csgray's native binary scene, `.csgb`: the Tree's arrays as fixed little-endian records, read
// with bulk loops rather than parsed, so a million primitives load in a fraction of a second.
// The layout is in csgb_layout.h and docs/native_format.md.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::native {

// Fails (naming `display_name`) on a tree check_tree rejects; the bytes round-trip bit-exactly.
Status encode_csgb(const Tree& tree, const std::string& display_name, std::string& out);

struct CsgbReadOptions {
    // The file's size (--max-file-bytes, before it is read) and the header's node (--max-nodes)
    // and triangle (--max-triangles) counts, before any array is allocated, are checked
    // against these.
    Limits limits;
};

// Validates everything (magic, version, counts against the size, index ranges, tree shape,
// finite numbers) before `out` is used; errors name `display_name` and the byte offset.
Status decode_csgb(std::string_view bytes, const std::string& display_name, Tree& out,
                   const CsgbReadOptions& options = {});

Status read_csgb_file(const std::string& path, Tree& out, const CsgbReadOptions& options = {});
Status write_csgb_file(const std::string& path, const Tree& tree);  // atomically

}  // namespace csgray::native
