#include "pipeline/names.h"

#include <cctype>
#include <filesystem>

namespace csgray::pipeline {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string lower_extension(const std::string& path) { return lower(std::filesystem::path(path).extension().string()); }

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
    std::string s;
    for (const std::string& item : items) s += (s.empty() ? "" : separator) + item;
    return s;
}

}  // namespace csgray::pipeline
