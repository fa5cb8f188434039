#include "core/read_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace csgray {

Status read_file_within(const Limits& limits, const std::string& path, std::string& data, const std::string& what) {
    data.clear();
    const SourceLocation where{path, 0, 0, {}};
    const std::string suffix = what.empty() ? "" : " " + what;
    std::ifstream f(path, std::ios::binary);
    if (!f) return Status::error(where, "cannot open" + suffix + ": " + std::strerror(errno));
    char buf[1 << 16];
    while (f.read(buf, sizeof buf) || f.gcount() > 0) {
        if (Status lim = check_file_bytes(limits, data.size() + size_t(f.gcount()), where); !lim.ok) return lim;
        data.append(buf, size_t(f.gcount()));
    }
    if (f.bad()) return Status::error(where, "cannot read" + suffix);
    return Status::success();
}

}  // namespace csgray
