// The colour scheme names a test runs over, read from OpenSCAD's own files without csgray's
// parser, so a scheme csgray failed to load still gets its test (and fails it).
#pragma once
#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <system_error>
#include <vector>

#include "core/color_scheme.h"
#include "test_helpers.h"

namespace csgray::test {

// Cornfield is built into openscad; the rest are the installed JSON files' "name".
inline std::vector<std::string> openscad_scheme_names() {
    std::vector<std::string> names{"Cornfield"};
    std::error_code ec;
    const std::regex name_re("\"name\"\\s*:\\s*\"([^\"]+)\"");
    for (std::filesystem::directory_iterator it(kOpenScadSchemeDir, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->path().extension() != ".json") continue;
        std::string text = read_file(it->path().string());
        std::smatch m;
        if (std::regex_search(text, m, name_re) && std::find(names.begin(), names.end(), m[1].str()) == names.end())
            names.push_back(m[1]);
    }
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace csgray::test
