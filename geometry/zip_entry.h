#pragma once
// One zip archive opened read-only for the import readers that read zips (3MF packages, OpenSCAD's
// zipped AMF), and its entries read within the zip entry limits: a size the entry lies about, or a
// bomb, is refused instead of read.
#include <zip.h>

#include <memory>
#include <string>
#include <string_view>

#include "core/limits.h"
#include "core/status.h"

namespace csgray::geometry {

struct ZipCloser {
    void operator()(zip_t* z) const { zip_discard(z); }  // read-only: nothing to write back
};
using ZipArchive = std::unique_ptr<zip_t, ZipCloser>;

// The archive whose bytes are `data` (a file read with read_file_within, so its size limit holds
// and a FIFO is refused rather than waited on; `data` must outlive the archive), or null with
// libzip's error code (ZIP_ER_NOZIP: no zip). An empty `data` is an archive without entries.
ZipArchive open_zip_archive(std::string_view data, int& error);

// The entry libzip's zip_name_locate finds for `name` with `flags` (ZIP_FL_NOCASE, ZIP_FL_NODIR);
// `found` false, and nothing read, when there is none. `kind` names the format in errors ("3MF").
Status read_zip_entry(zip_t* z, const std::string& name, zip_flags_t flags, const std::string& path,
                      const std::string& kind, const Limits& limits, std::string& out, bool& found);

// The entry at `index`.
Status read_zip_entry_at(zip_t* z, zip_uint64_t index, const std::string& path, const std::string& kind,
                         const Limits& limits, std::string& out);

}  // namespace csgray::geometry
