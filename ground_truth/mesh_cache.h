// Evaluated meshes on disk, one file per evaluation key: a re-render of an unchanged model skips
// CGAL. A file that does not read back whole and consistent counts as absent.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"
#include "ground_truth/ground_truth.h"

namespace csgray::ground_truth {

// The file's warnings come back located at the leaves of `tree` with the input indices they were
// stored with (locations are not part of the key: an edited file may move its leaves).
bool read_cached_mesh(const std::string& path, const Tree& tree, EvaluatedMesh& out);
// `warning_leaf`: per warning of `mesh`, the input index of the leaf it names, or -1.
Status write_cached_mesh(const std::string& path, const EvaluatedMesh& mesh, const std::vector<int32_t>& warning_leaf);

}  // namespace csgray::ground_truth
