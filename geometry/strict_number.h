#pragma once
// boost::lexical_cast's strictness, which OpenSCAD's DXF, AMF and SVG readers use: the whole
// text is the number, an optional single '+' allowed, no surrounding spaces.
#include <charconv>
#include <string_view>

namespace csgray::geometry {

template <class T>
bool parse_strict(std::string_view s, T& out) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty() || s.front() == '+') return false;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace csgray::geometry
