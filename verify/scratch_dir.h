// A private temporary folder for a check's files (scripts, reports, HOME), removed with
// everything in it on every path out.
#pragma once
#include <string>

#include "core/status.h"

namespace csgray::verify {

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

}  // namespace csgray::verify
