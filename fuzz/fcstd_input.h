// The fcstd fuzz target's input forms, shared with the regression test that replays its
// findings (tests/robustness/fuzz_regressions_test.cpp):
//  - bytes starting "PK": the zip itself (directory, names, sizes, compression);
//  - anything else: entries in plain text, "\n#@entry NAME\n" before each, stored into a valid
//    zip, so Document.xml and the .brp shapes are mutated as text instead of as deflate data
//    whose CRC would fail before any parser runs.
#pragma once
#include <zip.h>

#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace csgray::fuzz {

// Writes `bytes` as the .FCStd file `path` in the form above; false if nothing could be written.
inline bool write_fcstd_input(std::string_view bytes, const std::string& path) {
    if (bytes.substr(0, 2) == "PK") {
        FILE* f = std::fopen(path.c_str(), "wb");
        if (!f) return false;
        bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
        return std::fclose(f) == 0 && ok;
    }
    static const std::string_view mark = "\n#@entry ";
    std::vector<std::pair<std::string, std::string>> entries;
    size_t at = bytes.find(mark);
    while (at != std::string_view::npos) {
        size_t name_end = bytes.find('\n', at + mark.size());
        if (name_end == std::string_view::npos) break;
        size_t next = bytes.find(mark, name_end);
        entries.emplace_back(std::string(bytes.substr(at + mark.size(), name_end - at - mark.size())),
                             std::string(bytes.substr(name_end + 1, next == std::string_view::npos ? next : next - name_end - 1)));
        at = next;
    }
    int err = 0;
    // libzip writes the archive: the same library the reader uses, so the zip is well formed.
    zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
    if (!z) return false;
    for (auto& [name, body] : entries) {
        // zip_source_buffer does not copy: the strings outlive zip_close below.
        zip_source_t* src = zip_source_buffer(z, body.data(), body.size(), 0);
        if (!src) continue;
        zip_int64_t i = zip_file_add(z, name.c_str(), src, ZIP_FL_OVERWRITE | ZIP_FL_ENC_UTF_8);
        if (i < 0) {
            zip_source_free(src);
            continue;
        }
        zip_set_file_compression(z, zip_uint64_t(i), ZIP_CM_STORE, 0);
    }
    if (zip_close(z) != 0) {
        zip_discard(z);
        return false;
    }
    return true;
}

}  // namespace csgray::fuzz
