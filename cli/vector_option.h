// "X,Y,Z" and "WxH" command-line values.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"

namespace csgray::cli {

// "a,b,c,...": one or more finite numbers, spaces around each allowed; false on an empty part.
bool parse_numbers(const std::string& text, std::vector<double>& out);
std::optional<Vec3> parse_vec3(const std::string& text);
bool parse_size(const std::string& text, int& width, int& height);

}  // namespace csgray::cli
