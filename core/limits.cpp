#include "core/limits.h"

namespace csgray {

namespace {

Status check(uint64_t value, uint64_t limit, const char* what, const char* flag, const SourceLocation& where) {
    if (value <= limit) return Status::success();
    return Status::error(where, std::to_string(value) + " " + what + " exceed the limit of " + std::to_string(limit) +
                                    " (raise it with " + flag + ")");
}

}  // namespace

Status check_file_bytes(const Limits& limits, uint64_t bytes, const SourceLocation& where) {
    return check(bytes, limits.file_bytes, "bytes of input", "--max-file-bytes", where);
}
Status check_nodes(const Limits& limits, uint64_t nodes, const SourceLocation& where) {
    return check(nodes, limits.nodes, "nodes", "--max-nodes", where);
}
Status check_depth(const Limits& limits, uint64_t depth, const SourceLocation& where) {
    return check(depth, limits.depth, "levels of nesting", "--max-depth", where);
}
Status check_zip_entry_bytes(const Limits& limits, uint64_t bytes, const SourceLocation& where) {
    return check(bytes, limits.zip_entry_bytes, "uncompressed bytes in one zip entry", "--max-zip-entry-bytes", where);
}
Status check_zip_total_bytes(const Limits& limits, uint64_t bytes, const SourceLocation& where) {
    return check(bytes, limits.zip_total_bytes, "uncompressed bytes in the zip", "--max-zip-total-bytes", where);
}
Status check_mesh_triangles(const Limits& limits, uint64_t triangles, const SourceLocation& where) {
    return check(triangles, limits.mesh_triangles, "triangles", "--max-triangles", where);
}

}  // namespace csgray
