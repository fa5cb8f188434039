#include "importers/native/file_bytes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/input_file.h"
#include "core/limits.h"

namespace csgray::native {

namespace {

// Closes the descriptor on every way out.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

Status read_file_bytes(const std::string& path, const Limits& limits, std::string& out) {
    const SourceLocation where{path, 0, 0, {}};
    // Non-blocking open and a regular-file check before any read: a FIFO would block forever.
    int fd = -1;
    if (Status opened = open_input_file(path, fd); !opened.ok) return opened;
    const Descriptor file{fd};
    struct stat st {};
    if (::fstat(file.fd, &st) != 0) return Status::error(where, std::string("cannot stat: ") + std::strerror(errno));
    if (Status lim = check_file_bytes(limits, uint64_t(st.st_size), where); !lim.ok) return lim;
    // Exactly the size fstat gave, then one byte more to see whether the file grew: a file that
    // shrinks or grows while read (being rewritten) is reported as such; any other change is
    // caught by the decoders, which validate every byte.
    std::string bytes(size_t(st.st_size), '\0');
    size_t got = 0;
    while (got < bytes.size()) {
        // pread: plain reads from the descriptor, no mapping that truncation could invalidate.
        ssize_t r = ::pread(file.fd, bytes.data() + got, bytes.size() - got, off_t(got));
        if (r < 0 && errno == EINTR) continue;
        if (r == 0)
            return Status::error(where, "the file shrank while it was read (" + std::to_string(got) + " of " +
                                            std::to_string(bytes.size()) + " bytes); is it being written?");
        if (r < 0) return Status::error(where, std::string("cannot read: ") + std::strerror(errno));
        got += size_t(r);
    }
    char extra = 0;
    if (::pread(file.fd, &extra, 1, off_t(got)) > 0)
        return Status::error(where, "the file grew while it was read (past " + std::to_string(got) + " bytes); is it being written?");
    out = std::move(bytes);
    return Status::success();
}

}  // namespace csgray::native
