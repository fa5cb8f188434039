// A private temporary folder for a child program's files (openscad's exports, freecadcmd's
// script, report and HOME), removed with everything in it on every path out, a stop by a signal
// included (core/cleanup_registry.h).
#pragma once
#include <string>

#include "core/status.h"

namespace csgray {

class ScratchDir {
public:
    ScratchDir() = default;
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    ~ScratchDir();
    Status create(const std::string& prefix);
    std::string path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

}  // namespace csgray
