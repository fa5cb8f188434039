// The .FCStd container: a zip archive of Document.xml plus one BRep file per shape. Only the
// entries the document names are read, each bounded, so a hostile archive (a zip bomb, a
// lying size, a path-traversal name) is refused with a clear error before it costs memory.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/limits.h"
#include "core/status.h"

namespace csgray::freecad {

// The zip's own bounds beside core/limits' (Limits::zip_entry_bytes for one uncompressed entry,
// Limits::zip_total_bytes for everything read from one archive), which have CLI flags.
struct ArchiveLimits {
    uint64_t max_entries = 100000;
    // Uncompressed / compressed; FreeCAD's XML and BRep text compress 5-30x. Entries below
    // `ratio_floor_bytes` are exempt: a tiny file may compress far better and costs nothing.
    uint64_t max_ratio = 500;
    uint64_t ratio_floor_bytes = 1 << 20;
};

class Archive {
public:
    // Opens the zip and checks its directory: entry count and every name (no absolute path, no
    // "..", no backslash, no duplicate). Reads are checked against `limits` and `archive_limits`.
    static Status open(const std::string& path, const Limits& limits, const ArchiveLimits& archive_limits,
                       std::unique_ptr<Archive>& out);
    ~Archive();
    Archive(const Archive&) = delete;
    Archive& operator=(const Archive&) = delete;

    bool has(const std::string& name) const;
    // The whole entry, checked against the limits and against its declared size.
    Status read(const std::string& name, std::string& bytes);
    const std::string& path() const { return path_; }

private:
    Archive() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string path_;
    Limits limits_;
    ArchiveLimits archive_limits_;
    uint64_t total_read_ = 0;
};

// Whether an entry name stays inside the archive: relative, no "..", no backslash or NUL.
bool safe_entry_name(const std::string& name);

}  // namespace csgray::freecad
