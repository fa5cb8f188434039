// Hand-built .FCStd archives for the importer tests: a minimal Document.xml in FreeCAD 0.20's
// schema and a libzip writer, so that every edit an error case needs can be made exactly.
#pragma once
#include <gtest/gtest.h>

#include <zip.h>

#include <string>
#include <utility>
#include <vector>

#include "importers/freecad/fcstd_reader.h"
#include "test_helpers.h"

namespace csgray::test::fcstd {

using Entries = std::vector<std::pair<std::string, std::string>>;

inline void write_zip(const std::string& path, const Entries& entries) {
    int err = 0;
    zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
    ASSERT_NE(z, nullptr);
    for (const auto& [name, data] : entries) {
        zip_source_t* src = zip_source_buffer(z, data.data(), data.size(), 0);
        ASSERT_NE(src, nullptr);
        ASSERT_GE(zip_file_add(z, name.c_str(), src, ZIP_FL_ENC_UTF_8), 0) << name;
    }
    ASSERT_EQ(zip_close(z), 0);  // the buffers above live until here
}

struct Obj {
    std::string type, name, properties;
};

inline std::string link(const std::string& prop, const std::string& target) {
    return "<Property name=\"" + prop + "\" type=\"App::PropertyLink\"><Link value=\"" + target + "\"/></Property>";
}
inline std::string group(const std::vector<std::string>& members) {
    std::string s = "<Property name=\"Group\" type=\"App::PropertyLinkList\"><LinkList count=\"" +
                    std::to_string(members.size()) + "\">";
    for (const auto& m : members) s += "<Link value=\"" + m + "\"/>";
    return s + "</LinkList></Property>";
}
inline std::string length(const std::string& prop, double v) {
    return "<Property name=\"" + prop + "\" type=\"App::PropertyLength\"><Float value=\"" + std::to_string(v) +
           "\"/></Property>";
}
inline std::string shape(const std::string& file) {
    return "<Property name=\"Shape\" type=\"Part::PropertyPartShape\"><Part file=\"" + file + "\"/></Property>";
}
inline std::string visibility(bool shown) {
    return std::string("<Property name=\"Visibility\" type=\"App::PropertyBool\"><Bool value=\"") +
           (shown ? "true" : "false") + "\"/></Property>";
}
// An App::Link to `target`, in `file` (empty: this document).
inline std::string xlink(const std::string& target, const std::string& file = "") {
    return "<Property name=\"LinkedObject\" type=\"App::PropertyXLink\"><XLink file=\"" + file +
           "\" stamp=\"\" name=\"" + target + "\" sub=\"\" relative=\"true\"/></Property>";
}
inline std::string box_properties() { return length("Length", 1) + length("Width", 2) + length("Height", 3); }

inline std::string document(const std::vector<Obj>& objects) {
    std::string s = "<?xml version='1.0' encoding='utf-8'?>\n<Document SchemaVersion=\"4\" FileVersion=\"1\">\n<Objects>\n";
    for (const auto& o : objects) s += "<Object type=\"" + o.type + "\" name=\"" + o.name + "\"/>\n";
    s += "</Objects>\n<ObjectData>\n";
    for (const auto& o : objects) s += "<Object name=\"" + o.name + "\"><Properties>" + o.properties + "</Properties></Object>\n";
    return s + "</ObjectData>\n</Document>\n";
}

inline Status import(const test::TempDir& dir, const Entries& entries, Tree* tree_out = nullptr,
                     Diagnostics* warnings = nullptr, const std::string& name = "doc.FCStd") {
    std::string path = dir.file(name);
    write_zip(path, entries);
    Tree tree;
    Status st = freecad::read_fcstd_file(path, tree, warnings);
    if (tree_out) *tree_out = std::move(tree);
    return st;
}

}  // namespace csgray::test::fcstd
