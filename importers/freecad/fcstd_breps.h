// The reader's side of the BRep worker pool: every stored shape the shown objects need, read
// ahead in one parallel batch (fcstd_breps.cpp), then handed out per object as the tree is built.
// Private to importers/freecad/.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "importers/freecad/brep_pool.h"

namespace csgray::freecad::reading {

struct StoredShapes {
    struct Entry {
        BrepResult result;
        bool empty_brep = false;  // the archive entry holds no bytes (a body without features)
    };
    std::map<std::pair<size_t, bool>, Entry> read;  // by object and tessellate
    std::optional<BrepClock::time_point> deadline;  // the file's, from the first batch on
    std::map<std::string, BrepTolerance> tolerances;  // by object name, from GuiDocument.xml
    bool tolerances_read = false;
};

}  // namespace csgray::freecad::reading
