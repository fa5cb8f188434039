#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace csgray {

std::string file_kind_name(unsigned mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISLNK(mode)) return "a symbolic link";
    if (S_ISREG(mode)) return "a regular file";
    return "not a regular file";
}

Status open_input_file(const std::string& path, int& fd) {
    fd = -1;
    const SourceLocation where{path, 0, 0, {}};
    auto not_regular = [&](unsigned mode) {
        return Status::error(where, "cannot read: it is " + file_kind_name(mode) + ", not a regular file");
    };
    // stat first, so a device is not even opened (opening some has effects); the fstat after the
    // open is what counts, since the name may have been replaced in between.
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return not_regular(st.st_mode);
    int f = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (f < 0) return Status::error(where, std::string("cannot open: ") + std::strerror(errno));
    if (::fstat(f, &st) != 0) {
        int err = errno;
        ::close(f);
        return Status::error(where, std::string("cannot stat: ") + std::strerror(err));
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(f);
        return not_regular(st.st_mode);
    }
    if (int flags = ::fcntl(f, F_GETFL); flags >= 0) ::fcntl(f, F_SETFL, flags & ~O_NONBLOCK);
    fd = f;
    return Status::success();
}

Status check_input_file(const std::string& path) {
    int fd = -1;
    Status st = open_input_file(path, fd);
    if (fd >= 0) ::close(fd);
    return st;
}

}  // namespace csgray
