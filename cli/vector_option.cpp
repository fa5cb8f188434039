#include "cli/vector_option.h"

#include <charconv>
#include <cmath>

namespace csgray::cli {

namespace {

bool parse_double(std::string_view s, double& out) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && p == s.data() + s.size() && std::isfinite(out);
}

}  // namespace

bool parse_numbers(const std::string& text, std::vector<double>& out) {
    out.clear();
    std::string_view rest = text;
    while (true) {
        size_t comma = rest.find(',');
        double v = 0;
        if (!parse_double(rest.substr(0, comma), v)) return false;
        out.push_back(v);
        if (comma == std::string_view::npos) return true;
        rest = rest.substr(comma + 1);
    }
}

std::optional<Vec3> parse_vec3(const std::string& text) {
    std::vector<double> v;
    if (!parse_numbers(text, v) || v.size() != 3) return std::nullopt;
    return Vec3{v[0], v[1], v[2]};
}

bool parse_size(const std::string& text, int& width, int& height) {
    size_t x = text.find('x');
    if (x == std::string::npos) return false;
    auto parse_int = [](std::string_view s, int& out) {
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
        return ec == std::errc() && p == s.data() + s.size() && out > 0 && out <= kMaxSide;
    };
    return parse_int(std::string_view(text).substr(0, x), width) &&
           parse_int(std::string_view(text).substr(x + 1), height) && uint64_t(width) * uint64_t(height) <= kMaxPixels;
}

Status parse_size_option(const std::string& flag, const std::string& text, int& width, int& height, const std::string& example) {
    if (parse_size(text, width, height)) return Status::success();
    // Which rule it broke: the shape, a side, or the pixel cap.
    size_t x = text.find('x');
    long long w = 0, h = 0;
    auto whole = [](std::string_view s, long long& out) {
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
        return ec == std::errc() && p == s.data() + s.size();
    };
    if (x == std::string::npos || !whole(std::string_view(text).substr(0, x), w) || !whole(std::string_view(text).substr(x + 1), h))
        return Status::error({}, flag + " expects WxH (e.g. " + example + "), got '" + text + "'");
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide)
        return Status::error({}, flag + " " + text + ": each side must be 1 to " + std::to_string(kMaxSide) + " pixels");
    return Status::error({}, flag + " " + text + " is " + std::to_string(w * h) + " pixels, more than csgray's limit of " +
                                 std::to_string(kMaxPixels) + " (8192x8192; a frame takes about 150 bytes a pixel): give a smaller " + flag);
}

}  // namespace csgray::cli
