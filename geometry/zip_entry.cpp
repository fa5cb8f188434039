#include "geometry/zip_entry.h"

namespace csgray::geometry {

ZipArchive open_zip_archive(std::string_view data, int& error) {
    error = 0;
    zip_error_t e;
    zip_error_init(&e);
    zip_source_t* source = zip_source_buffer_create(data.data(), data.size(), 0, &e);  // borrowed bytes
    zip_t* z = source ? zip_open_from_source(source, ZIP_RDONLY, &e) : nullptr;
    if (!z) {
        error = zip_error_code_zip(&e);
        if (source) zip_source_free(source);  // on failure the source stays the caller's
    }
    zip_error_fini(&e);
    return ZipArchive(z);
}

Status read_zip_entry_at(zip_t* z, zip_uint64_t index, const std::string& path, const std::string& kind,
                         const Limits& limits, std::string& out) {
    out.clear();
    zip_stat_t st;
    zip_stat_init(&st);
    const char* raw = zip_get_name(z, index, ZIP_FL_ENC_GUESS);
    const std::string name = raw ? raw : "#" + std::to_string(index);
    if (zip_stat_index(z, index, 0, &st) != 0) return Status::error({path}, "cannot read " + kind + " entry " + name);
    if (!(st.valid & ZIP_STAT_SIZE)) return Status::error({path}, kind + " entry " + name + " has no size");
    if (Status lim = check_zip_entry_bytes(limits, st.size, {path}); !lim.ok) return lim;
    zip_file_t* f = zip_fopen_index(z, index, 0);
    if (!f) return Status::error({path}, "cannot read " + kind + " entry " + name);
    // One byte more than declared is asked for, so an entry longer than its header says is caught.
    out.assign(size_t(st.size) + 1, '\0');
    zip_int64_t got = 0, r = 0;
    while (uint64_t(got) < st.size + 1) {
        r = zip_fread(f, out.data() + got, st.size + 1 - uint64_t(got));
        if (r <= 0) break;
        got += r;
    }
    // libzip checks the CRC at the entry's end: a damaged entry fails there, after all its bytes.
    const std::string why = r < 0 ? zip_file_strerror(f) : "";
    zip_fclose(f);
    if (r < 0) {
        out.clear();
        return Status::error({path}, "cannot read " + kind + " entry " + name + ": " + why);
    }
    if (uint64_t(got) != st.size) {
        out.clear();
        return Status::error({path}, kind + " entry " + name + " is not the size it declares");
    }
    out.resize(size_t(got));
    return Status::success();
}

Status read_zip_entry(zip_t* z, const std::string& name, zip_flags_t flags, const std::string& path,
                      const std::string& kind, const Limits& limits, std::string& out, bool& found) {
    out.clear();
    const zip_int64_t index = zip_name_locate(z, name.c_str(), flags);
    found = index >= 0;
    if (!found) return Status::success();
    return read_zip_entry_at(z, zip_uint64_t(index), path, kind, limits, out);
}

}  // namespace csgray::geometry
