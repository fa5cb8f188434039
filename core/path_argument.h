// A file name handed to a child program (openscad, freecadcmd) as an argument must never be
// read as an option: a model called "-o.scad" or "--info.scad" would otherwise change what the
// child does. A relative path starting with '-' gets "./" in front; absolute paths and every
// other relative path already start with something else and are passed unchanged.
#pragma once
#include <string>

namespace csgray {

inline std::string path_argument(const std::string& path) {
    if (!path.empty() && path[0] == '-') return "./" + path;
    return path;
}

}  // namespace csgray
