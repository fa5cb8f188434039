// csgray::Tree -> FreeCAD 0.20 .FCStd: a zip of Document.xml (Part primitives with Placements,
// Part booleans; fcstd_objects.h says which leaf becomes what), GuiDocument.xml (colours,
// visibility) and one PartShapeN.brp per Part::Feature leaf. Every object is marked touched, so
// FreeCAD's first recompute builds the primitives and booleans from their parameters.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::exporters {

struct FcstdWriteOptions {
    std::string document_label;  // FreeCAD's document name; the file's stem by default
    std::string comment;         // the document's Comment property
};

struct FcstdReport {
    size_t objects = 0;
    size_t brep_features = 0;             // leaves stored as fixed BRep shapes, not parameters
    std::vector<std::string> brep_names;  // their object names (first 10)
};

Status write_fcstd_bytes(const Tree& tree, std::string& archive, const FcstdWriteOptions& options = {},
                         FcstdReport* report = nullptr);

// write_fcstd_bytes, then write_file_atomically; errors name `path`.
Status write_fcstd_file(const std::string& path, const Tree& tree, const FcstdWriteOptions& options = {},
                        FcstdReport* report = nullptr);

}  // namespace csgray::exporters
