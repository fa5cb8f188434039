#include "core/color_scheme.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

#include <fstream>
#include <sstream>

namespace csgray {

namespace {

bool parse_hex(const std::string& s, Rgb8& out) {
    if (s.size() != 7 || s[0] != '#') return false;
    auto nibble = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    int v[6];
    for (int i = 0; i < 6; ++i)
        if ((v[i] = nibble(s[i + 1])) < 0) return false;
    out = {uint8_t(v[0] * 16 + v[1]), uint8_t(v[2] * 16 + v[3]), uint8_t(v[4] * 16 + v[5])};
    return true;
}

}  // namespace

ColorScheme cornfield_scheme() {
    // OpenSCAD's src/colormap.cc, the scheme it compiles in.
    ColorScheme s;
    s.name = "Cornfield";
    s.background = {0xff, 0xff, 0xe5};
    s.axes = {0x00, 0x00, 0x00};
    s.base = {0xf9, 0xd7, 0x2c};
    s.cut = {0x9d, 0xcb, 0x51};
    s.cgal_face_front = {0xf9, 0xd7, 0x2c};
    s.cgal_face_back = {0x9d, 0xcb, 0x51};
    s.cgal_face_2d = {0x00, 0xbf, 0x99};
    s.cgal_edge_front = {0xff, 0xec, 0x5e};
    s.cgal_edge_back = {0xab, 0xd8, 0x56};
    s.crosshair = {0x80, 0x00, 0x00};
    return s;
}

ColorScheme freecad_scheme() {
    ColorScheme s = cornfield_scheme();
    s.name = "FreeCAD";
    // FreeCAD's "Classic Colors" defaults (Gui/PreferencePacks): DefaultShapeColor 0xCCCCCC, and
    // the background gradient from BackgroundColor2 (top) to BackgroundColor3 (bottom). FreeCAD
    // draws a solid, not a CSG preview: cut faces are no different from any other face.
    s.base = s.cut = s.cgal_face_front = s.cgal_face_back = {204, 204, 204};
    s.background = {51, 51, 101};
    s.background_bottom = {151, 151, 170};
    s.cut_faces = false;
    return s;
}

Status parse_color_scheme(const std::string& text, const std::string& file, ColorScheme& out) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    SourceLocation where{file};
    if (j.is_discarded() || !j.is_object()) return Status::error(where, "not a JSON colour scheme");
    ColorScheme s = cornfield_scheme();
    auto name = j.find("name");
    if (name == j.end() || !name->is_string() || name->get<std::string>().empty())
        return Status::error(where, "colour scheme without a \"name\"");
    s.name = name->get<std::string>();
    auto colors = j.find("colors");
    if (colors == j.end() || !colors->is_object()) return Status::error(where, "colour scheme without \"colors\"");
    const std::pair<const char*, Rgb8*> keys[] = {
        {"background", &s.background},           {"axes-color", &s.axes},
        {"opencsg-face-front", &s.base},         {"opencsg-face-back", &s.cut},
        {"cgal-face-front", &s.cgal_face_front}, {"cgal-face-back", &s.cgal_face_back},
        {"cgal-face-2d", &s.cgal_face_2d},       {"cgal-edge-front", &s.cgal_edge_front},
        {"cgal-edge-back", &s.cgal_edge_back},   {"crosshair", &s.crosshair},
    };
    for (const auto& [key, slot] : keys) {
        auto it = colors->find(key);
        if (it == colors->end()) continue;
        if (!it->is_string() || !parse_hex(it->get<std::string>(), *slot))
            return Status::error(where, std::string("colour \"") + key + "\" is not #rrggbb");
    }
    out = std::move(s);
    return Status::success();
}

std::vector<ColorScheme> installed_color_schemes(const std::string& dir) {
    std::vector<ColorScheme> schemes{cornfield_scheme()};
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().extension() == ".json") files.push_back(it->path());
    std::sort(files.begin(), files.end());
    for (const auto& path : files) {
        std::ifstream in(path, std::ios::binary);
        if (!in.is_open()) continue;
        std::ostringstream text_stream;
        text_stream << in.rdbuf();
        const std::string text = text_stream.str();
        ColorScheme s;
        if (!parse_color_scheme(text, path.string(), s).ok) continue;
        // A file that reuses a name does not shadow the first (Cornfield stays the built-in one).
        bool taken = std::any_of(schemes.begin(), schemes.end(), [&](const ColorScheme& t) { return t.name == s.name; });
        if (!taken) schemes.push_back(std::move(s));
    }
    std::sort(schemes.begin(), schemes.end(), [](const ColorScheme& a, const ColorScheme& b) { return a.name < b.name; });
    return schemes;
}

Status find_color_scheme(const std::string& name, ColorScheme& out, const std::string& dir) {
    std::vector<ColorScheme> schemes = installed_color_schemes(dir);
    std::string known;
    for (const ColorScheme& s : schemes) {
        if (s.name == name) {
            out = s;
            return Status::success();
        }
        known += (known.empty() ? "" : ", ") + ("'" + s.name + "'");
    }
    return Status::error({}, "unknown colour scheme '" + name + "'; known: " + known);
}

Look make_look(const ColorScheme& scheme, LookMode mode) {
    Look look;
    look.background = scheme.background;
    look.background_bottom = scheme.background_bottom ? *scheme.background_bottom : scheme.background;
    look.cut_faces = scheme.cut_faces;
    look.axes = scheme.axes;
    if (mode == LookMode::Preview) {
        look.base = scheme.base;
        look.cut = scheme.cut;
    } else {
        // What openscad --render shows (checked against 2021.01): the CGAL face colours, the
        // back one on the faces a difference() cut, color() ignored.
        look.base = scheme.cgal_face_front;
        look.cut = scheme.cgal_face_back;
        look.object_colors = false;
        look.modifiers = false;
        look.cut_faces = scheme.cut_faces;
    }
    return look;
}

}  // namespace csgray
