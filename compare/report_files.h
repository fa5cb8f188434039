// The file names inside a report folder, shared by the JSON and HTML writers.
#pragma once
#include <string>

#include "compare/report.h"

namespace csgray::compare {

std::string renderer_image(const Report& r, size_t renderer);
// kind: "hit", "depth", "normal", "ids"
std::string pair_image(size_t pair, const std::string& kind);
bool pair_has_ids(const PairResult& p);

}  // namespace csgray::compare
