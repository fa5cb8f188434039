#include "exporters/freecad/zip_archive.h"

#include <zip.h>

namespace csgray::exporters::freecad {

namespace {

std::string zip_message(zip_error_t* e) { return zip_error_strerror(e); }

}  // namespace

Status zip_archive(const std::vector<ArchiveEntry>& entries, std::string& archive) {
    zip_error_t error;
    zip_error_init(&error);
    // An empty in-memory source that libzip writes the archive into; kept past zip_close.
    zip_source_t* target = zip_source_buffer_create(nullptr, 0, 0, &error);
    if (!target) return Status::error({}, "libzip: " + zip_message(&error));
    zip_source_keep(target);
    zip_t* za = zip_open_from_source(target, ZIP_TRUNCATE, &error);
    if (!za) {
        Status st = Status::error({}, "libzip: " + zip_message(&error));
        zip_source_free(target);
        zip_error_fini(&error);
        return st;
    }
    for (const ArchiveEntry& e : entries) {
        // The bytes are borrowed (freep = 0): `entries` outlives zip_close, which reads them.
        zip_source_t* s = zip_source_buffer(za, e.bytes.data(), e.bytes.size(), 0);
        if (!s || zip_file_add(za, e.name.c_str(), s, ZIP_FL_ENC_UTF_8) < 0) {
            Status st = Status::error({}, "libzip: cannot add " + e.name + ": " + zip_strerror(za));
            if (s) zip_source_free(s);
            zip_discard(za);
            zip_source_free(target);
            return st;
        }
    }
    if (zip_close(za) < 0) {
        Status st = Status::error({}, std::string("libzip: ") + zip_strerror(za));
        zip_discard(za);
        zip_source_free(target);
        return st;
    }
    // Read the finished archive back out of the memory source.
    zip_stat_t stat;
    zip_stat_init(&stat);
    Status st;
    if (zip_source_stat(target, &stat) < 0 || zip_source_open(target) < 0) {
        st = Status::error({}, "libzip: cannot read the archive back");
    } else {
        archive.resize(size_t(stat.size));
        zip_int64_t n = zip_source_read(target, archive.data(), stat.size);
        if (n < 0 || zip_uint64_t(n) != stat.size) st = Status::error({}, "libzip: short read of the archive");
        zip_source_close(target);
    }
    zip_source_free(target);
    return st;
}

}  // namespace csgray::exporters::freecad
