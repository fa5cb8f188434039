#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/cleanup_registry.h"

namespace csgray {

Status write_temporary_file(const std::string& path, std::string_view bytes, std::string& temp) {
    namespace fs = std::filesystem;
    temp.clear();
    fs::path target(path);
    fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    // mkstemp: a unique name in the target's folder, so the final rename stays on one filesystem.
    int fd = mkostemp(tmpl.data(), O_CLOEXEC);
    if (fd < 0) return Status::error({path}, std::string("cannot create output: ") + std::strerror(errno));
    // Removed by a stop (SIGINT/SIGTERM) that comes before the rename: registered until the
    // caller has published or removed it (forgotten here on every failure).
    cleanup::add_file(tmpl);
    struct ForgetUnlessKept {
        const std::string& file;
        bool kept = false;
        ~ForgetUnlessKept() {
            if (!kept) cleanup::remove_file(file);
        }
    } forget{tmpl};
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            int err = errno;
            ::close(fd);
            ::unlink(tmpl.c_str());
            return Status::error({path}, std::string("write failed: ") + std::strerror(err));
        }
        done += size_t(n);
    }
    // mkstemp creates 0600; outputs get what open() would have given them: 0666 less the umask.
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    int sync_error = ::fsync(fd) != 0 ? errno : 0;
    int close_error = ::close(fd) != 0 ? errno : 0;
    if (sync_error || close_error) {
        ::unlink(tmpl.c_str());
        return Status::error({path}, std::string("write failed: ") + std::strerror(sync_error ? sync_error : close_error));
    }
    temp = tmpl;
    forget.kept = true;
    return Status::success();
}

Status write_file_atomically(const std::string& path, std::string_view bytes) {
    std::string temp;
    if (Status st = write_temporary_file(path, bytes, temp); !st.ok) return st;
    const bool moved = std::rename(temp.c_str(), path.c_str()) == 0;
    const int err = errno;
    if (!moved) ::unlink(temp.c_str());
    cleanup::remove_file(temp);
    if (!moved) return Status::error({path}, std::string("cannot move output into place: ") + std::strerror(err));
    return Status::success();
}

}  // namespace csgray
