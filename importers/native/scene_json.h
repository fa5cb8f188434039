// csgray's native scene as JSON, for small hand-written scenes and for diffs: the same arrays as
// `.csgb` (nodes by index, primitives, polyhedra, meshes), with defaults for what a person would
// rather not type. Schema and example: docs/native_format.md.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::native {

// Every number is written so that reading it back gives the same bits (-0.0 included); fails
// on a tree check_tree rejects.
Status encode_json(const Tree& tree, const std::string& display_name, std::string& out);

struct JsonReadOptions {
    // The file's size (--max-file-bytes, before it is read) and the node count (--max-nodes,
    // before the tree is built) are checked against these.
    Limits limits;
};

// Syntax errors and schema errors are located `file:line:col` and name the JSON path
// (e.g. /primitives/3/transform); tree errors (cycles, bad indices) name the node's path.
Status decode_json(std::string_view text, const std::string& display_name, Tree& out,
                   const JsonReadOptions& options = {});

Status read_json_file(const std::string& path, Tree& out, const JsonReadOptions& options = {});
Status write_json_file(const std::string& path, const Tree& tree);  // atomically

}  // namespace csgray::native
