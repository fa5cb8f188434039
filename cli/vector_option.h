// "X,Y,Z" and "WxH" command-line values.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/status.h"

namespace csgray::cli {

// "a,b,c,...": one or more finite numbers, spaces around each allowed; false on an empty part.
bool parse_numbers(const std::string& text, std::vector<double>& out);
std::optional<Vec3> parse_vec3(const std::string& text);
bool parse_size(const std::string& text, int& width, int& height);

// The largest frame a command renders: a frame's rays, hits and outputs take ~150 bytes a pixel.
inline constexpr uint64_t kMaxPixels = uint64_t(1) << 26;  // 8192 x 8192
inline constexpr int kMaxSide = 32768;

// parse_size with the reason on failure, naming `flag`: not WxH at all, a side out of range, or
// more than kMaxPixels (the message names the cap).
Status parse_size_option(const std::string& flag, const std::string& text, int& width, int& height,
                         const std::string& example = "1280x720");

}  // namespace csgray::cli
