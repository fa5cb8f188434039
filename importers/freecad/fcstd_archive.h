// The .FCStd container: a zip archive of Document.xml plus one BRep file per shape. Only the
// entries the document names are read, each bounded, so a hostile archive (a zip bomb, a
// lying size, a path-traversal name) is refused with a clear error before it costs memory.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/status.h"

namespace csgray::freecad {

struct ArchiveLimits {
    uint64_t max_entries = 100000;
    uint64_t max_entry_bytes = 512ull << 20;  // one uncompressed entry
    uint64_t max_total_bytes = 2ull << 30;    // everything read from one archive
    // Uncompressed / compressed; FreeCAD's XML and BRep text compress 5-30x. Entries below
    // `ratio_floor_bytes` are exempt: a tiny file may compress far better and costs nothing.
    uint64_t max_ratio = 500;
    uint64_t ratio_floor_bytes = 1 << 20;
};

class Archive {
public:
    // Opens the zip and checks its directory: entry count and every name (no absolute path, no
    // "..", no backslash, no duplicate).
    static Status open(const std::string& path, const ArchiveLimits& limits, std::unique_ptr<Archive>& out);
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
    ArchiveLimits limits_;
    uint64_t total_read_ = 0;
};

// Whether an entry name stays inside the archive: relative, no "..", no backslash or NUL.
bool safe_entry_name(const std::string& name);

}  // namespace csgray::freecad
