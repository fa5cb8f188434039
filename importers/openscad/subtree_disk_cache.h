// Evaluated subtrees kept on disk between processes, so that a second `csgray render` of a model
// (or a viewer started again) does not evaluate again what an earlier process did: one file per
// subtree, named by a hash of its cache key, holding the whole key (a collision is a miss), the
// result and the warnings evaluating it gave. Written to a temporary name and renamed, so a
// reader never sees half a file; anything unreadable is a miss, never an error.
#pragma once
#include <string>

#include "core/status.h"
#include "importers/openscad/subtree.h"

namespace csgray::openscad {

struct DiskCachedSubtree {
    EvaluatedSubtree result;
    Diagnostics warnings;
    bool two_d = false;
    bool by_openscad = false;
    std::string fallback_reason;
};

// False when `dir` has no entry for `key` (or a damaged one).
bool load_cached_subtree(const std::string& dir, const std::string& key, DiskCachedSubtree& out);
// Best effort: a cache that cannot be written only costs the next process time.
void store_cached_subtree(const std::string& dir, const std::string& key, const DiskCachedSubtree& entry);

}  // namespace csgray::openscad
