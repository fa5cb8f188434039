// verify/: the real freecadcmd and openscad as judges of a file (convert --verify's checks),
// called directly on files nobody here wrote by hand: FreeCAD's own fixtures and plain OpenSCAD.
#include <gtest/gtest.h>

#include <string>

#include "test_helpers.h"
#include "verify/freecad_check.h"
#include "verify/openscad_check.h"

namespace csgray {
namespace {

TEST(FreecadCheck, AcceptsADocumentFreecadWroteAndMeasuresIt) {
    // booleans.FCStd was saved by FreeCAD itself (tests/importers/freecad/make_fixtures.py).
    verify::FreecadReport report;
    const std::string fixture = test::source_path("tests/importers/freecad/fixtures/booleans.FCStd");
    Status st = verify::check_with_freecad(fixture, "booleans.FCStd", {}, report);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_GT(report.objects, 1);
    EXPECT_FALSE(report.tops.empty());
    EXPECT_GT(report.volume, 0.0);
}

TEST(FreecadCheck, RefusesAnArchiveFreecadCannotOpen) {
    test::TempDir dir;
    test::write_file(dir.file("broken.FCStd"), std::string("PK\x03\x04", 4) + "not really a zip");
    verify::FreecadReport report;
    verify::FreecadCheckOptions o;
    o.timeout_seconds = 120;
    Status st = verify::check_with_freecad(dir.file("broken.FCStd"), "shown.FCStd", o, report);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("shown.FCStd"), std::string::npos) << st.to_string();
}

TEST(OpenscadCheck, AcceptsACsgTreeAndCountsWhatOpenscadReadBack) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), "difference() { cube(size = [2, 2, 2], center = true); sphere(r = 1.3); }\n"
                                        "translate([4, 0, 0]) cylinder(h = 1, r1 = 1, r2 = 1, center = false);\n");
    verify::OpenscadReport report;
    Status st = verify::check_with_openscad(dir.file("m.csg"), "m.csg", {}, report);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_EQ(report.primitives, 3u);
}

TEST(OpenscadCheck, RefusesAProgramOpenscadRejectsNamingTheFile) {
    test::TempDir dir;
    test::write_file(dir.file("bad.scad"), "cube([1, 1, 1]);\ncube(\n");
    verify::OpenscadReport report;
    Status st = verify::check_with_openscad(dir.file("bad.scad"), "shown.scad", {}, report);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("shown.scad"), std::string::npos) << st.to_string();
}

}  // namespace
}  // namespace csgray
