// BRep shapes for the worker-pool tests: FreeCAD's own from the committed fixtures, damaged ones
// from the fuzzer's findings (tests/robustness/fuzz_cases/fcstd/, in fuzz/fcstd_input.h's
// stitched text form), and documents built around them.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fcstd_builder.h"
#include "importers/freecad/fcstd_archive.h"
#include "test_helpers.h"

namespace csgray::test::brep {

// Every PartShape*.brp of a fixture, in entry-name order: (entry name, bytes).
inline std::vector<std::pair<std::string, std::string>> fixture_breps(const std::string& fixture) {
    std::vector<std::pair<std::string, std::string>> out;
    std::unique_ptr<freecad::Archive> archive;
    Status st = freecad::Archive::open(source_path("tests/importers/freecad/fixtures/" + fixture), {}, {}, archive);
    EXPECT_TRUE(st.ok) << st.to_string();
    if (!st.ok) return out;
    for (int i = 0; i < 100; ++i) {
        std::string name = "PartShape" + (i ? std::to_string(i) : std::string()) + ".brp";
        if (!archive->has(name)) continue;
        std::string bytes;
        EXPECT_TRUE(archive->read(name, bytes).ok);
        out.emplace_back(name, bytes);
    }
    return out;
}

// One shape from a fuzz case: the text after "#@entry PartShape.brp" up to the next entry.
inline std::string fuzz_case_brep(const std::string& name) {
    const std::string text = read_file(source_path("tests/robustness/fuzz_cases/fcstd/" + name));
    const std::string mark = "\n#@entry PartShape.brp\n";
    size_t at = text.find(mark);
    EXPECT_NE(at, std::string::npos) << name;
    if (at == std::string::npos) return {};
    at += mark.size();
    size_t end = text.find("\n#@entry ", at);
    return text.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

inline std::string shape_property(const std::string& file) { return fcstd::shape(file); }

// A document of `objects` with the shape entries `shapes`, and GuiDocument.xml when given.
inline void write_document(const std::string& path, const std::vector<fcstd::Obj>& objects,
                           const fcstd::Entries& shapes, const std::string& gui_document = "") {
    fcstd::Entries entries = {{"Document.xml", fcstd::document(objects)}};
    if (!gui_document.empty()) entries.emplace_back("GuiDocument.xml", gui_document);
    entries.insert(entries.end(), shapes.begin(), shapes.end());
    fcstd::write_zip(path, entries);
}

// GuiDocument.xml as FreeCAD writes it, with Deviation / AngularDeflection per view provider.
struct ViewTolerance {
    std::string object;
    double deviation, angular_deflection;
};
inline std::string gui_document(const std::vector<ViewTolerance>& views) {
    std::string s = "<?xml version='1.0' encoding='utf-8'?>\n<Document SchemaVersion=\"1\">\n<ViewProviderData Count=\"" +
                    std::to_string(views.size()) + "\">\n";
    for (const auto& v : views)
        s += "<ViewProvider name=\"" + v.object + "\" expanded=\"0\"><Properties Count=\"2\">"
             "<Property name=\"AngularDeflection\" type=\"App::PropertyAngle\"><Float value=\"" +
             std::to_string(v.angular_deflection) +
             "\"/></Property>"
             "<Property name=\"Deviation\" type=\"App::PropertyFloatConstraint\"><Float value=\"" +
             std::to_string(v.deviation) + "\"/></Property></Properties></ViewProvider>\n";
    return s + "</ViewProviderData>\n</Document>\n";
}

}  // namespace csgray::test::brep
