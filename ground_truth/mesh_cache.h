// Evaluated meshes on disk, one file per evaluation key: a re-render of an unchanged model skips
// CGAL. A file that does not read back whole and consistent counts as absent.
#pragma once
#include <string>

#include "core/status.h"
#include "ground_truth/ground_truth.h"

namespace csgray::ground_truth {

bool read_cached_mesh(const std::string& path, EvaluatedMesh& out);
Status write_cached_mesh(const std::string& path, const EvaluatedMesh& mesh);

}  // namespace csgray::ground_truth
