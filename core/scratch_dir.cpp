#include "core/scratch_dir.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/cleanup_registry.h"

namespace csgray {

ScratchDir::~ScratchDir() {
    if (path_.empty()) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    cleanup::remove_folder(path_);
}

Status ScratchDir::create(const std::string& prefix) {
    std::string templ = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (!mkdtemp(templ.data()))
        return Status::error({}, std::string("cannot create a temporary folder: ") + std::strerror(errno));
    path_ = templ;
    cleanup::add_folder(path_);  // a stop by a signal removes it too
    return Status::success();
}

}  // namespace csgray
