// Reading a whole input file under the --max-file-bytes limit, checked while it is read (a file
// growing underneath cannot get past it either), with errors naming the path: the one way every
// reader of a file (STL, OFF, .csg, heightmaps) takes it in.
#pragma once
#include <string>

#include "core/limits.h"
#include "core/status.h"

namespace csgray {

// `what` names the file in messages ("cannot open height map: ..."); empty: just "cannot open".
Status read_file_within(const Limits& limits, const std::string& path, std::string& data, const std::string& what = "");

}  // namespace csgray
