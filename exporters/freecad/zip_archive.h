// A zip archive built in memory with libzip, so the caller writes it atomically in one piece.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/status.h"

namespace csgray::exporters::freecad {

struct ArchiveEntry {
    std::string name;   // path inside the archive
    std::string bytes;
};

// Entries in the given order (FreeCAD reads Document.xml first and then the files it names).
Status zip_archive(const std::vector<ArchiveEntry>& entries, std::string& archive);

}  // namespace csgray::exporters::freecad
