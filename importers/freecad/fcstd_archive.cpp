#include "importers/freecad/fcstd_archive.h"

#include <unistd.h>
#include <zip.h>

#include <set>
#include <sstream>

#include "core/input_file.h"

namespace csgray::freecad {

struct Archive::Impl {
    zip_t* zip = nullptr;
    ~Impl() {
        if (zip) zip_discard(zip);  // read-only: nothing to write back
    }
};

Archive::~Archive() = default;

bool safe_entry_name(const std::string& name) {
    if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos ||
        name.find('\0') != std::string::npos || name.find(':') != std::string::npos)
        return false;
    std::istringstream parts(name);
    std::string part;
    while (std::getline(parts, part, '/'))
        if (part == "..") return false;
    return true;
}

Status Archive::open(const std::string& path, const Limits& limits, const ArchiveLimits& archive_limits,
                     std::unique_ptr<Archive>& out) {
    int err = 0;
    // Opened without blocking and checked to be a regular file (a FIFO would hang libzip's read),
    // then handed to libzip as that descriptor, so the checked file is the one read.
    int fd = -1;
    if (Status st = open_input_file(path, fd); !st.ok) return st;
    // libzip: FCStd is a plain zip; RDONLY so a damaged file is never "repaired" on disk.
    zip_t* z = zip_fdopen(fd, ZIP_RDONLY | ZIP_CHECKCONS, &err);
    if (!z) {
        ::close(fd);  // zip_fdopen owns the descriptor only when it succeeds
        zip_error_t ze;
        zip_error_init_with_code(&ze, err);
        std::string why = zip_error_strerror(&ze);
        zip_error_fini(&ze);
        return Status::error({path}, "cannot open as a FreeCAD document (zip archive): " + why);
    }
    std::unique_ptr<Archive> a(new Archive());
    a->impl_ = std::make_unique<Impl>();
    a->impl_->zip = z;
    a->path_ = path;
    a->limits_ = limits;
    a->archive_limits_ = archive_limits;
    zip_int64_t n = zip_get_num_entries(z, 0);
    if (n < 0 || uint64_t(n) > archive_limits.max_entries)
        return Status::error({path}, "archive has " + std::to_string(n) + " entries (limit " +
                                         std::to_string(archive_limits.max_entries) + ")");
    std::set<std::string> seen;
    for (zip_int64_t i = 0; i < n; ++i) {
        const char* raw = zip_get_name(z, zip_uint64_t(i), ZIP_FL_ENC_RAW);
        std::string name = raw ? raw : "";
        if (!name.empty() && name.back() == '/') continue;  // a directory entry holds no data
        if (!safe_entry_name(name))
            return Status::error({path}, "archive entry name '" + name + "' escapes the archive (absolute or '..' path)");
        if (!seen.insert(name).second)
            return Status::error({path}, "archive holds two entries named '" + name + "'");
    }
    out = std::move(a);
    return Status::success();
}

bool Archive::has(const std::string& name) const {
    return zip_name_locate(impl_->zip, name.c_str(), 0) >= 0;
}

Status Archive::read(const std::string& name, std::string& bytes) {
    if (!safe_entry_name(name))
        return Status::error({path_}, "refusing archive entry name '" + name + "' (absolute or '..' path)");
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat(impl_->zip, name.c_str(), 0, &st) != 0)
        return Status::error({path_}, "archive has no entry '" + name + "'");
    if (!(st.valid & ZIP_STAT_SIZE) || !(st.valid & ZIP_STAT_COMP_SIZE))
        return Status::error({path_}, "archive entry '" + name + "' has no recorded size");
    if (Status lim = check_zip_entry_bytes(limits_, st.size, {path_}); !lim.ok) {
        lim.message = "archive entry '" + name + "': " + lim.message;
        return lim;
    }
    if (st.size >= archive_limits_.ratio_floor_bytes && st.size > st.comp_size * archive_limits_.max_ratio)
        return Status::error({path_}, "archive entry '" + name + "' expands " + std::to_string(st.comp_size) +
                                          " bytes to " + std::to_string(st.size) + " (ratio over " +
                                          std::to_string(archive_limits_.max_ratio) + ": a zip bomb?)");
    if (Status lim = check_zip_total_bytes(limits_, total_read_ + st.size, {path_}); !lim.ok) {
        lim.message = "reading archive entry '" + name + "': " + lim.message;
        return lim;
    }
    zip_file_t* f = zip_fopen(impl_->zip, name.c_str(), 0);
    if (!f) return Status::error({path_}, "cannot read archive entry '" + name + "': " + zip_strerror(impl_->zip));
    // One byte more than declared: an entry whose data is longer than its header says is refused.
    bytes.assign(size_t(st.size) + 1, '\0');
    zip_int64_t got = 0;
    while (uint64_t(got) < st.size + 1) {
        zip_int64_t r = zip_fread(f, bytes.data() + got, st.size + 1 - uint64_t(got));
        if (r < 0) {
            std::string why = zip_file_strerror(f);
            zip_fclose(f);
            return Status::error({path_}, "archive entry '" + name + "' is damaged: " + why);
        }
        if (r == 0) break;
        got += r;
    }
    zip_fclose(f);
    if (uint64_t(got) != st.size)
        return Status::error({path_}, "archive entry '" + name + "' holds " + std::to_string(got) +
                                          " bytes, not the declared " + std::to_string(st.size));
    bytes.resize(size_t(st.size));
    total_read_ += st.size;
    return Status::success();
}

}  // namespace csgray::freecad
