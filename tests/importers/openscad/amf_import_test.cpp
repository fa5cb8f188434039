// import() of an AMF evaluated inside csgray (geometry/amf_reader.h), judged against the real
// openscad 2021.01: openscad's own AMF export of a model, plain and zipped as its AmfImporterZIP
// reads it, and hand-written AMFs of several objects and of the quirks its reader has, give the
// vertices of openscad's STL of the same import; a model importing one loads with no openscad run
// beyond the .csg export.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "exporters/freecad/zip_archive.h"
#include "geometry/amf_reader.h"
#include "geometry/threemf_reader.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/scad_runner.h"
#include "openscad_oracle.h"
#include "test_helpers.h"
#include "in_process_load.h"
#include "xml_entity_targets.h"

using namespace csgray;
using namespace csgray::openscad;
namespace scad = csgray::test::scad;

namespace {

std::string vertex(double x, double y, double z) {
    return "<vertex><coordinates><x>" + std::to_string(x) + "</x><y>" + std::to_string(y) + "</y><z>" + std::to_string(z) +
           "</z></coordinates></vertex>";
}
// A box from `lo` to `hi` as one AMF object (12 triangles, outward).
std::string box_object(int id, double x0, double y0, double z0, double x1, double y1, double z1) {
    std::string s = "<object id=\"" + std::to_string(id) + "\"><mesh><vertices>";
    for (int c = 0; c < 8; ++c) s += vertex(c & 1 ? x1 : x0, c & 2 ? y1 : y0, c & 4 ? z1 : z0);
    s += "</vertices><volume>";
    const int tri[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& t : tri)
        s += "<triangle><v1>" + std::to_string(t[0]) + "</v1><v2>" + std::to_string(t[1]) + "</v2><v3>" +
             std::to_string(t[2]) + "</v3></triangle>";
    return s + "</volume></mesh></object>";
}
std::string amf(const std::string& body) { return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<amf unit=\"millimeter\">\n" + body + "\n</amf>\n"; }

std::vector<Vec3> all_vertices(const std::vector<TriangleMesh>& meshes) {
    std::vector<Vec3> out;
    for (const TriangleMesh& m : meshes) out.insert(out.end(), m.vertices.begin(), m.vertices.end());
    return out;
}

// Ours and openscad's vertices of import("path"), and our warnings.
void expect_openscads_vertices(const test::TempDir& dir, const std::string& path, const std::string& name,
                               size_t objects, bool warns = false) {
    SCOPED_TRACE(name);
    std::vector<TriangleMesh> ours;
    Diagnostics warnings;
    const Status st = geometry::read_amf_file(path, {}, ours, &warnings);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_EQ(ours.size(), objects);
    EXPECT_EQ(!warnings.empty(), warns) << (warnings.empty() ? "" : warnings[0].to_string());
    const TriangleMesh theirs = scad::openscad_mesh(dir, "import(\"" + path + "\");", name);
    ASSERT_FALSE(theirs.vertices.empty());
    EXPECT_TRUE(scad::same_point_set(all_vertices(ours), theirs.vertices));
}

TEST(AmfImport, OpenscadsOwnExportReadsBack) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    test::write_file(dir.file("part.scad"),
                     "difference() { cube([10, 8, 6]); translate([5, 4, -1]) cylinder(r = 2.5, h = 8, $fn = 11); }\n");
    ASSERT_TRUE(scad::openscad_export(dir.file("part.scad"), dir.file("part.amf")));
    expect_openscads_vertices(dir, dir.file("part.amf"), "own_export", 1);
}

TEST(AmfImport, ObjectsAndQuirksAsOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    // Two objects apart: OpenSCAD's CGAL union changes no vertex; csgray keeps both as parts.
    test::write_file(dir.file("two.amf"), amf(box_object(0, 0, 0, 0, 2, 3, 4) + box_object(1, 5, 0, 0, 6, 1, 1)));
    expect_openscads_vertices(dir, dir.file("two.amf"), "two_objects", 2);
    // A number with a space ends the reading (boost::lexical_cast): the first object stays.
    std::string broken = box_object(1, 5, 0, 0, 6, 1, 1);
    broken.replace(broken.find("<x>"), 3, "<x> ");
    test::write_file(dir.file("stop.amf"), amf(box_object(0, 0, 0, 0, 2, 3, 4) + broken));
    expect_openscads_vertices(dir, dir.file("stop.amf"), "stops_at_bad_number", 1, true);
    // An empty element spoils the paths after it in openscad too: it imports nothing.
    test::write_file(dir.file("meta.amf"), amf("<metadata type=\"name\"/>" + box_object(0, 0, 0, 0, 1, 1, 1)));
    test::write_file(dir.file("meta.scad"), "import(\"" + dir.file("meta.amf") + "\");\n");
    std::string log;
    EXPECT_NE(test::run_command("openscad -o " + dir.file("meta.stl") + " " + dir.file("meta.scad") + " 2>&1", &log), 0);
    EXPECT_NE(log.find("empty"), std::string::npos) << log;
    std::vector<TriangleMesh> ours;
    EXPECT_TRUE(geometry::read_amf_file(dir.file("meta.amf"), {}, ours).ok);
    EXPECT_TRUE(ours.empty());
}

// Truncated XML: openscad warns and (for a small file) imports nothing; csgray names the line.
TEST(AmfReader, TruncatedXmlIsAnErrorNamingTheLine) {
    std::vector<TriangleMesh> out;
    const std::string whole = amf(box_object(0, 0, 0, 0, 2, 3, 4) + box_object(1, 5, 0, 0, 6, 1, 1));
    const Status st = geometry::parse_amf(whole.substr(0, whole.find("<object id=\"1\"") + 60), "cut.amf", {}, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, "cut.amf");
    EXPECT_GT(st.where.line, 0);
    EXPECT_TRUE(out.empty());
}

TEST(AmfReader, BadIndexIsAnErrorNamingTheLine) {
    std::vector<TriangleMesh> out;
    std::string bad = box_object(0, 0, 0, 0, 1, 1, 1);
    bad.replace(bad.find("<v1>0</v1>"), 10, "<v1>8</v1>");
    Status st = geometry::parse_amf(amf(bad), "bad.amf", {}, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, "bad.amf");
    EXPECT_GT(st.where.line, 0);
    EXPECT_TRUE(out.empty());
    // An empty element has no end tag: as in OpenSCAD, the paths after it match nothing.
    st = geometry::parse_amf(amf("<metadata type=\"name\"/>" + box_object(0, 0, 0, 0, 1, 1, 1)), "m.amf", {}, out);
    EXPECT_TRUE(st.ok);
    EXPECT_TRUE(out.empty());
}

TEST(AmfImport, ModelLoadsWithoutOpenscadSubprocesses) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    test::write_file(dir.file("two.amf"), amf(box_object(0, 0, 0, 0, 2, 3, 4) + box_object(1, 1, 1, 1, 6, 2, 2)));
    const std::string path = dir.file("m.scad");
    test::write_file(path, "hull() import(\"two.amf\");\ntranslate([10, 0, 0]) import(\"two.amf\");\n");
    test_support::expect_loads_in_process(path, 2);
}

// A zip of `entries` (deflated, as libzip writes them) at `path`.
void write_zip(const std::string& path, const std::vector<exporters::freecad::ArchiveEntry>& entries) {
    std::string bytes;
    const Status st = exporters::freecad::zip_archive(entries, bytes);
    ASSERT_TRUE(st.ok) << st.to_string();
    test::write_file(path, bytes);
}

// OpenSCAD's AmfImporterZIP: the entry named as the file, directories in the archive ignored,
// else (with a warning) a single entry of any name, else nothing (its "Can't open import file"
// warning, an empty model; csgray: an error naming the file, as for a file it cannot read).
TEST(AmfImport, ZippedAmfReadsAsOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    test::write_file(dir.file("part.scad"),
                     "difference() { cube([10, 8, 6]); translate([5, 4, -1]) cylinder(r = 2.5, h = 8, $fn = 11); }\n"
                     "translate([14, 0, 0]) sphere(3, $fn = 7);\n");
    ASSERT_TRUE(scad::openscad_export(dir.file("part.scad"), dir.file("part.amf")));
    const std::string exported = test::read_file(dir.file("part.amf"));
    const std::string two = amf(box_object(0, 0, 0, 0, 2, 3, 4) + box_object(1, 5, 0, 0, 6, 1, 1));
    // Named as the file, in a folder of the archive, beside another entry that comes first.
    write_zip(dir.file("named.amf"), {{"other.amf", two}, {"sub/named.amf", exported}});
    expect_openscads_vertices(dir, dir.file("named.amf"), "zip_named_entry", 1);
    // One entry of another name: openscad warns ("Trying to read single entry") and reads it.
    write_zip(dir.file("single.amf"), {{"Whatever.AMF", two}});
    expect_openscads_vertices(dir, dir.file("single.amf"), "zip_single_entry", 2, true);
    std::string log;
    test::write_file(dir.file("single.scad"), "import(\"" + dir.file("single.amf") + "\");\n");
    EXPECT_EQ(test::run_command("openscad -o " + dir.file("single.stl") + " " + dir.file("single.scad") + " 2>&1", &log), 0);
    EXPECT_NE(log.find("Trying to read single entry"), std::string::npos) << log;
    // Two entries, none named as the file (names compare case-sensitively): openscad imports nothing.
    write_zip(dir.file("none.amf"), {{"NONE.AMF", exported}, {"b.amf", two}});
    test::write_file(dir.file("none.scad"), "import(\"" + dir.file("none.amf") + "\");\n");
    EXPECT_NE(test::run_command("openscad -o " + dir.file("none.stl") + " " + dir.file("none.scad") + " 2>&1", &log), 0);
    EXPECT_NE(log.find("Can't read file"), std::string::npos) << log;
    EXPECT_NE(log.find("empty"), std::string::npos) << log;
    std::vector<TriangleMesh> ours;
    const Status st = geometry::read_amf_file(dir.file("none.amf"), {}, ours);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, dir.file("none.amf"));
    EXPECT_TRUE(ours.empty());
}

// Bad zipped AMFs are errors naming the file (or the entry), never a crash or an empty model.
TEST(AmfReader, BrokenZipsAreLocatedErrors) {
    test::TempDir dir;
    std::string bad = box_object(0, 0, 0, 0, 1, 1, 1);
    bad.replace(bad.find("<v1>0</v1>"), 10, "<v1>8</v1>");
    write_zip(dir.file("bad.amf"), {{"bad.amf", "\n" + amf(bad)}});
    std::vector<TriangleMesh> out;
    Status st = geometry::read_amf_file(dir.file("bad.amf"), {}, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, dir.file("bad.amf") + ":bad.amf");
    EXPECT_GT(st.where.line, 1);
    // A cut archive (the central directory gone) starts as a zip but is none.
    std::string whole;
    const Status zipped = exporters::freecad::zip_archive({{"cut.amf", amf(box_object(0, 0, 0, 0, 1, 1, 1))}}, whole);
    ASSERT_TRUE(zipped.ok);
    test::write_file(dir.file("cut.amf"), whole.substr(0, whole.size() / 2));
    st = geometry::read_amf_file(dir.file("cut.amf"), {}, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, dir.file("cut.amf"));
    EXPECT_NE(st.message.find("zip"), std::string::npos) << st.message;
    // An entry bigger than the zip entry limit is refused before it is inflated.
    Limits small;
    small.zip_entry_bytes = 100;
    write_zip(dir.file("big.amf"), {{"big.amf", amf(box_object(0, 0, 0, 0, 1, 1, 1))}});
    st = geometry::read_amf_file(dir.file("big.amf"), small, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, dir.file("big.amf"));
    // An empty file is no zip: the XML reader's error.
    test::write_file(dir.file("empty.amf"), "");
    EXPECT_FALSE(geometry::read_amf_file(dir.file("empty.amf"), {}, out).ok);
    // A FIFO nobody writes to is refused, not waited on by libzip (the test finishing shows it).
    ASSERT_EQ(mkfifo(dir.file("fifo.amf").c_str(), 0600), 0);
    st = geometry::read_amf_file(dir.file("fifo.amf"), {}, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, dir.file("fifo.amf"));
    ASSERT_EQ(mkfifo(dir.file("fifo.3mf").c_str(), 0600), 0);
    st = geometry::read_3mf_file(dir.file("fifo.3mf"), {}, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, dir.file("fifo.3mf"));
}

TEST(AmfImport, ZippedModelLoadsWithoutOpenscadSubprocesses) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    write_zip(dir.file("z.amf"), {{"z.amf", amf(box_object(0, 0, 0, 0, 2, 3, 4) + box_object(1, 1, 1, 1, 6, 2, 2))}});
    const std::string path = dir.file("m.scad");
    test::write_file(path, "hull() import(\"z.amf\");\ntranslate([10, 0, 0]) import(\"z.amf\");\n");
    test_support::expect_loads_in_process(path, 2);
}

// .csg input takes the same in-process evaluation (no openscad involved at all: no export either).
TEST(AmfImport, ZippedAmfInCsgInputIsEvaluatedInProcess) {
    test::TempDir dir;
    write_zip(dir.file("z.amf"), {{"z.amf", amf(box_object(0, 0, 0, 0, 2, 3, 4))}});
    test::write_file(dir.file("m.csg"), "hull() {\n\timport(file = \"z.amf\", layer = \"\", origin = [0, 0], scale = 1, "
                                        "convexity = 1, $fn = 0, $fa = 12, $fs = 2, timestamp = 0);\n}\n");
    test_support::expect_loads_in_process(dir.file("m.csg"), 1);
}

}  // namespace

namespace {

// 3MF: openscad's own export reads back with openscad's vertices (lib3mf's floats), and the model
// part's objects, quirks and errors as lib3mf and import_3mf.cc have them.
TEST(ThreeMfImport, OpenscadsOwnExportReadsBack) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    test::write_file(dir.file("part.scad"), "difference() { cube([10, 8, 6]); translate([5, 4, -1]) cylinder(r = 2.5, h = 8, "
                                            "$fn = 11); }\ntranslate([20, 0, 0]) sphere(3.3, $fn = 9);\n");
    ASSERT_TRUE(scad::openscad_export(dir.file("part.scad"), dir.file("part.3mf")));
    std::vector<TriangleMesh> ours;
    const Status st = geometry::read_3mf_file(dir.file("part.3mf"), {}, ours);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(ours.size(), 1u);  // openscad writes one object
    const TriangleMesh theirs = scad::openscad_mesh(dir, "import(\"" + dir.file("part.3mf") + "\");", "back");
    ASSERT_FALSE(theirs.vertices.empty());
    EXPECT_TRUE(scad::same_point_set(ours[0].vertices, theirs.vertices));
    // And a model importing it loads with no openscad run beyond the export.
    test::write_file(dir.file("m.scad"), "import(\"part.3mf\");\n");
    test_support::expect_loads_in_process(dir.file("m.scad"));
}

// An external entity is never read: one naming a file that holds a number leaves that number
// out of the vertices, and one naming a FIFO nobody writes to does not block (the test finishing
// shows it).
TEST(AmfReader, ExternalEntitiesAreNeverRead) {
    test::TempDir dir;
    test::EntityTargets to;
    ASSERT_TRUE(test::make_entity_targets(dir, "7.5", to));
    std::string body = box_object(0, 0, 0, 0, 1, 1, 1);
    body.replace(body.find("<x>1.000000</x>"), 15, "<x>&n;</x>");
    body.replace(body.find("<y>1.000000</y>"), 15, "<y>&f;</y>");
    const std::string doc = "<?xml version=\"1.0\"?>\n<!DOCTYPE amf [\n<!ENTITY n SYSTEM \"" + to.file +
                            "\">\n<!ENTITY f SYSTEM \"" + to.fifo + "\">\n]>\n<amf unit=\"millimeter\">\n" + body + "\n</amf>\n";
    std::vector<TriangleMesh> out;
    const Status st = geometry::parse_amf(doc, "ent.amf", {}, out);
    EXPECT_TRUE(st.ok) << st.to_string();
    for (const Vec3& v : all_vertices(out)) EXPECT_NE(v.x, 7.5);
}

// nan and inf, which from_chars reads, are no coordinates: an error naming the line, not a model
// that turns empty.
TEST(AmfReader, NonFiniteCoordinatesAreLocatedErrors) {
    for (const char* bad : {"nan", "inf", "-inf"}) {
        SCOPED_TRACE(bad);
        std::string body = box_object(0, 0, 0, 0, 1, 1, 1);
        body.replace(body.find("<z>1.000000</z>"), 15, std::string("<z>") + bad + "</z>");
        std::vector<TriangleMesh> out;
        const Status st = geometry::parse_amf(amf(body), "nan.amf", {}, out);
        EXPECT_FALSE(st.ok);
        EXPECT_EQ(st.where.file, "nan.amf");
        EXPECT_EQ(st.where.line, 3);
        EXPECT_TRUE(out.empty());
    }
}

// A coordinate beyond a float's range (lib3mf keeps floats) is an error naming the line; so is
// one that is not a number, and no vertex is made from it.
TEST(ThreeMfReader, CoordinatesBeyondAFloatAreLocatedErrors) {
    const std::string head = "<?xml version=\"1.0\"?>\n<model xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\" "
                             "unit=\"millimeter\"><resources>\n<object id=\"1\" type=\"model\"><mesh><vertices>\n";
    const std::string tail = "\n<vertex x=\"1\" y=\"0\" z=\"0\"/><vertex x=\"0\" y=\"1\" z=\"0\"/></vertices><triangles>"
                             "<triangle v1=\"0\" v2=\"1\" v3=\"2\"/></triangles></mesh></object></resources></model>";
    for (const char* v : {"<vertex x=\"1e39\" y=\"0\" z=\"0\"/>", "<vertex x=\"0\" y=\"-3.5e38\" z=\"0\"/>",
                          "<vertex x=\"0\" y=\"0\" z=\"inf\"/>", "<vertex x=\"zz\" y=\"0\" z=\"0\"/>"}) {
        SCOPED_TRACE(v);
        std::vector<TriangleMesh> out;
        const Status st = geometry::parse_3mf_model(head + v + tail, "big.model", {}, out);
        EXPECT_FALSE(st.ok);
        EXPECT_EQ(st.where.file, "big.model");
        EXPECT_EQ(st.where.line, 4);  // the vertex
        EXPECT_TRUE(out.empty());
    }
}

TEST(ThreeMfReader, ObjectsIndicesAndFloats) {
    const std::string head = "<?xml version=\"1.0\"?><model xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\" "
                             "unit=\"millimeter\"><resources>";
    auto tet = [](int id, double dx) {
        std::string s = "<object id=\"" + std::to_string(id) + "\" type=\"model\"><mesh><vertices>";
        const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (const auto& v : p)
            s += "<vertex x=\"" + std::to_string(v[0] + dx) + "\" y=\"" + std::to_string(v[1]) + "\" z=\"" + std::to_string(v[2]) + "\"/>";
        s += "<vertex x=\"9\" y=\"9\" z=\"9\"/></vertices><triangles><triangle v1=\"0\" v2=\"2\" v3=\"1\"/>"
             "<triangle v1=\"0\" v2=\"1\" v3=\"3\"/><triangle v1=\"1\" v2=\"2\" v3=\"3\"/><triangle v1=\"0\" v2=\"3\" v3=\"2\"/>"
             "</triangles></mesh></object>";
        return s;
    };
    std::vector<TriangleMesh> out;
    // Two mesh objects and a components object (not a mesh, as lib3mf's mesh iterator skips it).
    Status st = geometry::parse_3mf_model(head + tet(1, 0) + tet(2, 0.1) +
                                              "<object id=\"3\"><components><component objectid=\"1\"/></components></object>"
                                              "</resources><build><item objectid=\"3\"/></build></model>",
                                          "m.model", {}, out);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].vertices.size(), 4u);  // the unused fifth vertex is left out
    EXPECT_EQ(out[1].vertices[0].x, double(float(0.1)));
    std::string bad = head + tet(1, 0) + "</resources></model>";
    bad.replace(bad.find("v3=\"3\""), 6, "v3=\"7\"");
    st = geometry::parse_3mf_model(bad, "bad.model", {}, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, "bad.model");
    EXPECT_TRUE(out.empty());
    EXPECT_FALSE(geometry::read_3mf_file("/nonexistent/x.3mf", {}, out).ok);
}

TEST(ThreeMfReader, TruncatedXmlIsAnErrorNamingTheLine) {
    // Cut inside the second line's vertex list: libxml2's error at the end, on line 2, no mesh.
    const std::string cut = "<?xml version=\"1.0\"?>\n<model unit=\"millimeter\"><resources><object id=\"1\"><mesh><vertices>"
                            "<vertex x=\"1\" y=\"0\" z=\"0\"/>";
    std::vector<TriangleMesh> out(1);
    const Status st = geometry::parse_3mf_model(cut, "cut.model", {}, out);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, "cut.model");
    EXPECT_EQ(st.where.line, 2);
    EXPECT_EQ(st.message.rfind("malformed 3MF model: ", 0), 0u) << st.message;
    EXPECT_TRUE(out.empty());
}

}  // namespace
