#include "core/scratch_dir.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace csgray {

ScratchDir::~ScratchDir() {
    if (path_.empty()) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

Status ScratchDir::create(const std::string& prefix) {
    std::string templ = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (!mkdtemp(templ.data()))
        return Status::error({}, std::string("cannot create a temporary folder: ") + std::strerror(errno));
    path_ = templ;
    return Status::success();
}

}  // namespace csgray
