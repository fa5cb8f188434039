#include "core/read_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/input_file.h"

namespace csgray {

Status read_file_within(const Limits& limits, const std::string& path, std::string& data, const std::string& what) {
    data.clear();
    const SourceLocation where{path, 0, 0, {}};
    const std::string suffix = what.empty() ? "" : " " + what;
    int fd = -1;
    // Non-blocking open and a regular-file check first: a FIFO or a device would block forever.
    if (Status st = open_input_file(path, fd); !st.ok) {
        if (!suffix.empty() && st.message.rfind("cannot open", 0) == 0) st.message.insert(11, suffix);
        return st;
    }
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    char buf[1 << 16];
    while (true) {
        ssize_t got = ::read(fd, buf, sizeof buf);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) return Status::error(where, "cannot read" + suffix + ": " + std::strerror(errno));
        if (got == 0) break;
        // Checked while reading, so a file growing under us cannot get past the limit either.
        if (Status lim = check_file_bytes(limits, data.size() + size_t(got), where); !lim.ok) return lim;
        data.append(buf, size_t(got));
    }
    return Status::success();
}

}  // namespace csgray
