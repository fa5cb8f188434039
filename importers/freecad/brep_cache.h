// Tessellated BRep shapes kept on disk between processes, so that a second `csgray render` of a
// FreeCAD document (or a viewer started again) does not run OpenCASCADE again: one file per
// shape, named by a hash of the BRep's bytes and everything the result depends on (tolerance,
// read-only or tessellated, text or binary, OCCT's version, this format's version). The file
// repeats the key, so a collision of names is a miss. Written to a temporary name and renamed,
// so a reader never sees half a file; anything unreadable is a miss, never an error.
#pragma once
#include <string>

#include "importers/freecad/brep_mesh.h"

namespace csgray::freecad {

// The key of one shape's result: 32 hex digits.
std::string brep_cache_key(const std::string& brep, bool binary, const BrepMeshOptions& options);

// False when `dir` has no entry for `key` (or a damaged one). Only successful reads are stored.
bool load_cached_brep(const std::string& dir, const std::string& key, const SourceLocation& where,
                      TriangleMesh& mesh, BrepInfo& info);
// Best effort: a cache that cannot be written only costs the next process time.
void store_cached_brep(const std::string& dir, const std::string& key, const TriangleMesh& mesh, const BrepInfo& info);

}  // namespace csgray::freecad
