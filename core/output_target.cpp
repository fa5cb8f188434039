#include "core/output_target.h"

#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/cleanup_registry.h"
#include "core/input_file.h"

namespace csgray {

namespace fs = std::filesystem;

namespace {

std::string error_text(int err) { return std::strerror(err); }

// The descriptor a /dev/fd-style name stands for, -1 for any other name. Such a name is the
// caller's open file (a pipe, a terminal, a file the shell opened with `>`): it is written as
// that stream, never resolved to a file and replaced.
int descriptor_of(const std::string& path) {
    if (path == "-" || path == "/dev/stdout") return 1;
    if (path == "/dev/stderr") return 2;
    for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        const size_t n = std::strlen(prefix);
        if (path.size() > n && path.compare(0, n, prefix) == 0 && path.find_first_not_of("0123456789", n) == std::string::npos &&
            path.size() - n < 6)
            return std::stoi(path.substr(n));
    }
    return -1;
}

// The input `st` is, or null.
const std::string* input_with_identity(const struct stat& st, const OutputRule& rule) {
    for (const std::string& input : rule.inputs) {
        struct stat in {};
        if (::stat(input.c_str(), &in) == 0 && in.st_dev == st.st_dev && in.st_ino == st.st_ino) return &input;
    }
    return nullptr;
}

Status is_input_error(const std::string& path, const std::string& input) {
    return Status::error({path}, "output is the input file " + input + "; csgray never writes over its input");
}

Status exists_error(const std::string& path) {
    return Status::error({path}, "output exists; pass --force to replace it");
}

Status write_all(int fd, std::string_view bytes, const std::string& path, const std::string& what) {
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            // A descriptor the caller left non-blocking: wait until it takes more.
            pollfd p{fd, POLLOUT, 0};
            ::poll(&p, 1, -1);
            continue;
        }
        if (n < 0) return Status::error({path}, "cannot write " + what + ": " + error_text(errno));
        done += size_t(n);
    }
    return Status::success();
}

// A character device or a FIFO, opened for writing without creating, truncating or blocking
// (a FIFO nobody reads is an error, not a hang), and checked again after the open.
Status write_in_place(const OutputTarget& t, std::string_view bytes) {
    int fd = ::open(t.file.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        if (errno == ENXIO) return Status::error({t.path}, "cannot write: it is a FIFO and no program is reading it");
        return Status::error({t.path}, "cannot open for writing: " + error_text(errno));
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
        ::close(fd);
        return Status::error({t.path}, "cannot write: it changed into another kind of file while csgray worked");
    }
    if (int flags = ::fcntl(fd, F_GETFL); flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    Status st_write = write_all(fd, bytes, t.path, "the output");
    if (::close(fd) != 0 && st_write.ok && errno != EINTR)
        return Status::error({t.path}, "cannot write the output: " + error_text(errno));
    return st_write;
}

// `temp` becomes `file`: a plain rename where replacing is allowed; otherwise one that fails
// when the name exists, so the check and the publish are one step.
Status publish_file(const std::string& temp, const std::string& file, const std::string& path, bool replace) {
    auto fail = [&](Status st) {
        ::unlink(temp.c_str());
        return st;
    };
    if (replace) {
        if (::rename(temp.c_str(), file.c_str()) != 0)
            return fail(Status::error({path}, "cannot move output into place: " + error_text(errno)));
        return Status::success();
    }
    if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, file.c_str(), RENAME_NOREPLACE) == 0) return Status::success();
    if (errno == EEXIST) return fail(exists_error(path));
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
        return fail(Status::error({path}, "cannot move output into place: " + error_text(errno)));
    // A file system without RENAME_NOREPLACE: link() fails on an existing name just the same.
    if (::link(temp.c_str(), file.c_str()) != 0) {
        if (errno == EEXIST) return fail(exists_error(path));
        return fail(Status::error({path}, "cannot move output into place without replacing (" + error_text(errno) +
                                              "); pass --force to allow a plain rename"));
    }
    ::unlink(temp.c_str());
    return Status::success();
}

// The bytes of a finished temporary file (for a stream or a device target).
Status read_temp(const std::string& temp, const std::string& path, std::string& bytes) {
    int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return Status::error({path}, "cannot read the finished output: " + error_text(errno));
    char buf[1 << 16];
    while (true) {
        ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int err = errno;
            ::close(fd);
            return Status::error({path}, "cannot read the finished output: " + error_text(err));
        }
        if (n == 0) break;
        bytes.append(buf, size_t(n));
    }
    ::close(fd);
    return Status::success();
}

}  // namespace

bool is_stdout_path(const std::string& path) { return descriptor_of(path) == 1; }

Status resolve_output(const std::string& path, const OutputRule& rule, OutputTarget& out) {
    out = {};
    out.path = path;
    if (path.empty()) return Status::error({}, "an output name is empty");
    if (int fd = descriptor_of(path); fd >= 0) {
        struct stat st {};
        if (::fstat(fd, &st) != 0) return Status::error({path}, "cannot write: descriptor " + std::to_string(fd) + " is not open");
        if (const std::string* input = input_with_identity(st, rule)) return is_input_error(path, *input);
        out.kind = OutputTarget::Kind::Descriptor;
        out.fd = fd;
        return Status::success();
    }
    out.file = path;
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno != ENOENT) return Status::error({path}, "cannot write: " + error_text(errno));
        // A new file: its folder must be there (found now, not after the work).
        const fs::path parent = fs::path(path).parent_path();
        struct stat dir {};
        if (!parent.empty() && (::stat(parent.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode)))
            return Status::error({path}, "cannot write: the folder " + parent.string() + " does not exist");
        return Status::success();
    }
    if (S_ISLNK(st.st_mode)) {
        std::error_code ec;
        const fs::path target = fs::canonical(path, ec);
        if (ec || ::stat(path.c_str(), &st) != 0)
            return Status::error({path}, "cannot write: it is a symbolic link to a missing file; give the file's own name");
        out.file = target.string();
    }
    if (const std::string* input = input_with_identity(st, rule)) return is_input_error(path, *input);
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
        out.kind = OutputTarget::Kind::InPlace;
        return Status::success();
    }
    if (!S_ISREG(st.st_mode))
        return Status::error({path}, "cannot write: it is " + file_kind_name(st.st_mode) + "; give a file name");
    if (!rule.force) return exists_error(path);
    out.exists = true;
    return Status::success();
}

Status resolve_outputs(const std::vector<std::string>& paths, const OutputRule& rule, std::vector<OutputTarget>& out) {
    out.clear();
    for (const std::string& p : paths) {
        OutputTarget t;
        if (Status st = resolve_output(p, rule, t); !st.ok) return st;
        for (const OutputTarget& earlier : out) {
            bool same = false;
            if (t.kind == OutputTarget::Kind::Descriptor || earlier.kind == OutputTarget::Kind::Descriptor) {
                same = t.kind == earlier.kind && t.fd == earlier.fd;
            } else if (t.kind == OutputTarget::Kind::File && earlier.kind == OutputTarget::Kind::File) {
                std::error_code ec;
                same = fs::absolute(t.file, ec).lexically_normal() == fs::absolute(earlier.file, ec).lexically_normal() ||
                       (t.exists && earlier.exists && fs::equivalent(t.file, earlier.file, ec));
            }
            if (same) return Status::error({p}, "two outputs are the same file (" + earlier.path + " and " + p + ")");
        }
        out.push_back(t);
    }
    return Status::success();
}

std::string output_folder(const std::string& path) {
    std::error_code ec;
    OutputTarget t;
    OutputRule anything;
    anything.force = true;
    if (resolve_output(path, anything, t).ok && t.kind != OutputTarget::Kind::File) return fs::temp_directory_path(ec).string();
    const fs::path file(t.file.empty() ? path : t.file);
    return file.has_parent_path() ? file.parent_path().string() : std::string(".");
}

Status write_output(const std::string& path, std::string_view bytes, const OutputRule& rule) {
    OutputTarget t;
    if (Status st = resolve_output(path, rule, t); !st.ok) return st;
    switch (t.kind) {
        case OutputTarget::Kind::Descriptor:
            return write_all(t.fd, bytes, path, t.fd == 1 ? "to standard output" : "the output");
        case OutputTarget::Kind::InPlace:
            return write_in_place(t, bytes);
        case OutputTarget::Kind::File:
            break;
    }
    std::string temp;
    if (Status st = write_temporary_file(t.file, bytes, temp); !st.ok) return st.where.file = path, st;
    if (t.exists) {
        // A replaced file keeps its permissions, as a truncating write would have left them.
        struct stat old {};
        if (::stat(t.file.c_str(), &old) == 0) ::chmod(temp.c_str(), old.st_mode & 07777);
    }
    // Registered for a stop until now (write_temporary_file); publish_file renames or removes it.
    Status published = publish_file(temp, t.file, path, rule.force);
    cleanup::remove_file(temp);
    return published;
}

Status publish_output(const std::string& temp, const std::string& path, const OutputRule& rule) {
    OutputTarget t;
    Status st = resolve_output(path, rule, t);
    if (st.ok && t.kind != OutputTarget::Kind::File) {
        std::string bytes;
        st = read_temp(temp, path, bytes);
        if (st.ok) st = t.kind == OutputTarget::Kind::Descriptor ? write_all(t.fd, bytes, path, "to standard output")
                                                                 : write_in_place(t, bytes);
    }
    if (!st.ok || t.kind != OutputTarget::Kind::File) {
        ::unlink(temp.c_str());
        return st;
    }
    return publish_file(temp, t.file, path, rule.force);
}

}  // namespace csgray
