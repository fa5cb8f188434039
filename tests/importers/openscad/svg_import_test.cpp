// import() of an SVG evaluated inside csgray (geometry/svg_reader.h), judged against the real
// openscad 2021.01: hand-written SVGs of each element, path command, transform and page unit it
// reads, strokes included, have the points of openscad's linear_extrude of the same import (its
// binary STL), nested <svg>s included (libsvg's reading of them, which no browser shares); a model
// importing an SVG loads with no openscad run beyond the .csg export.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "geometry/clipper_2d.h"
#include "geometry/extrude.h"
#include "geometry/svg_reader.h"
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

struct SvgCase {
    const char* name;
    std::string svg;
    std::string args;  // import()'s other arguments
    double dpi = 72;
    bool center = false;
};

void PrintTo(const SvgCase& c, std::ostream* os) { *os << c.name; }

std::string page(const std::string& attrs, const std::string& body) {
    return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" " + attrs + ">\n" + body + "\n</svg>\n";
}

std::vector<SvgCase> svg_cases() {
    const std::string shapes =
        "<rect x=\"10\" y=\"10\" width=\"30\" height=\"20\"/>\n"
        "<circle cx=\"70\" cy=\"20\" r=\"12\"/>\n"
        "<ellipse cx=\"20\" cy=\"60\" rx=\"15\" ry=\"7\"/>\n"
        "<polygon points=\"50,50 90,55 70,90\"/>\n"
        "<title>ignored text</title><defs><rect x=\"0\" y=\"0\" width=\"500\" height=\"500\"/></defs>";
    return {
        {"shapes_viewbox_mm", page("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"", shapes), ""},
        {"shapes_px_no_viewbox", page("width=\"400px\" height=\"300px\"", shapes), ""},
        {"unitless_dpi_and_center", page("width=\"300\" height=\"200\" viewBox=\"-10 -20 150 100\"", shapes),
         "dpi = 96, center = true", 96, true},
        {"aspect_xmaxymin_slice",
         page("width=\"80mm\" height=\"40mm\" viewBox=\"0 0 100 100\" preserveAspectRatio=\"xMaxYMin slice\"", shapes), ""},
        {"aspect_none", page("width=\"80mm\" height=\"40mm\" viewBox=\"0 0 100 100\" preserveAspectRatio=\"none\"", shapes),
         ""},
        {"path_lines",
         page("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"",
              "<path d=\"M10,10 L40,10 40,40 H10 Z m50,0 l20,0 v20 h-20 z M 10 60 l 10-5 10 5.5.5 1e1 0 z\"/>"),
         ""},
        {"path_curves",
         page("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"",
              "<path d=\"M10,50 C10,10 50,10 50,50 S90,90 90,50 Q70,80 50,90 T10,50 Z\"/>"
              "<path d=\"M60,10 A15,10 30 1,1 90,20 a5,5 0 0,0 -10,5 z\"/>"),
         ""},
        {"rounded_rect",
         page("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"",
              "<rect x=\"10\" y=\"10\" width=\"60\" height=\"30\" rx=\"8\"/><rect x=\"10\" y=\"50\" width=\"30\" height=\"30\" "
              "ry=\"40\"/>"),
         ""},
        {"transforms",
         page("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\" transform=\"translate(500, 0)\"",
              "<g transform=\"translate(10,5) rotate(30)\"><rect width=\"20\" height=\"10\"/>"
              "<g transform=\"scale(2 1.5)\"><circle cx=\"10\" cy=\"10\" r=\"3\" transform=\"rotate(45, 10, 10)\"/></g></g>"
              "<polygon points=\"0,0 10,0 0,10\" transform=\"matrix(1 0.5 -0.5 1 60 60)\"/><g/>"
              "<rect x=\"60\" y=\"10\" width=\"10\" height=\"10\" transform=\"skewX(30) skewY(-20)\"/>"
              "<rect x=\"30\" y=\"70\" width=\"10\" height=\"10\" transform=\"skewX(45)\"/>"),
         ""},
        // Strokes: Clipper offsets of half the stroke width, each cap and join kind, from the
        // attribute or the style; <text> makes nothing.
        {"strokes",
         page("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"",
              "<line x1=\"10\" y1=\"10\" x2=\"40\" y2=\"20\" stroke-width=\"3\" stroke-linecap=\"round\"/>"
              "<polyline points=\"10,40 30,60 50,40\" style=\"fill:none;stroke-width:4;stroke-linejoin:round\"/>"
              "<polyline points=\"60,40 80,60 90,40\" stroke-width=\"2\" stroke-linejoin=\"bevel\" stroke-linecap=\"butt\"/>"
              "<path d=\"M10,80 Q30,60 50,80 T90,80\" stroke-width=\"2.5\" stroke-linecap=\"square\"/>"
              "<path d=\"M60,10 L90,10 M60,20 L90,25 L60,30 Z\"/>"
              "<text x=\"5\" y=\"95\">label<tspan dx=\"2\">more</tspan></text>"),
         ""},
        // A nested <svg>: its x, y and transform= ignored, its size and viewBox the page of every
        // shape (scale 2 here), and it stays on libsvg's stack: the rect after it is its child,
        // and the end of the <g> pops it, so the rotated rect after the <g> still gets its translate.
        {"nested_svg_page_and_stack",
         page("width=\"100mm\" height=\"80mm\" viewBox=\"0 0 100 80\"",
              "<rect x=\"10\" y=\"10\" width=\"20\" height=\"10\"/>\n<g transform=\"translate(5,3)\">\n"
              "<svg x=\"40\" y=\"20\" width=\"50mm\" height=\"30mm\" viewBox=\"0 0 25 15\" transform=\"translate(7,7)\">"
              "<rect x=\"1\" y=\"1\" width=\"5\" height=\"5\"/></svg>\n<rect x=\"60\" y=\"50\" width=\"8\" height=\"8\"/>\n"
              "</g>\n<rect x=\"70\" y=\"5\" width=\"6\" height=\"6\" transform=\"rotate(10)\"/>"),
         ""},
        // Without a viewBox a nested page changes only the height (the root's scale stays); with
        // center the bounding box takes each shape at the scale of the page before it.
        {"nested_svg_without_viewbox_centred",
         page("width=\"60mm\" height=\"60mm\" viewBox=\"0 0 30 30\"",
              "<circle cx=\"10\" cy=\"10\" r=\"4\"/><svg width=\"200px\" height=\"150px\"><g transform=\"scale(1.5)\">"
              "<polygon points=\"1,1 9,2 4,8\"/></g><svg viewBox=\"0 0 10 10\" width=\"40mm\" height=\"20mm\" "
              "preserveAspectRatio=\"xMaxYMax slice\"><rect x=\"2\" y=\"3\" width=\"4\" height=\"2\"/></svg></svg>"
              "<ellipse cx=\"20\" cy=\"25\" rx=\"6\" ry=\"2\"/>"),
         "center = true", 72, true},
        // preserveAspectRatio="none" on the last page keeps the alignment an earlier page set;
        // strokes and paths inside nested pages.
        {"nested_svg_aspect_none_keeps_alignment",
         page("width=\"50mm\" height=\"100mm\" viewBox=\"0 0 100 100\"",
              "<svg width=\"80mm\" height=\"40mm\" viewBox=\"-5 -5 50 50\"><path d=\"M0,0 L30,0 L15,20 Z\"/>"
              "<line x1=\"0\" y1=\"30\" x2=\"40\" y2=\"35\" stroke-width=\"3\"/></svg>"
              "<svg width=\"70mm\" height=\"30mm\" viewBox=\"0 0 35 20\" preserveAspectRatio=\"none\">"
              "<rect x=\"20\" y=\"10\" width=\"10\" height=\"5\" rx=\"2\"/></svg>"),
         ""},
    };
}

std::vector<Vec3> extrude_points(const geometry::Polygon2d& p) {
    geometry::LinearExtrude e;
    e.height = 1;
    TriangleMesh m;
    EXPECT_TRUE(geometry::linear_extrude_mesh(p, e, m).ok);
    return m.vertices;
}

class SvgShapeTest : public testing::TestWithParam<SvgCase> {};

TEST_P(SvgShapeTest, OutlinesHaveOpenscadsPoints) {
    CSGRAY_REQUIRE_OPENSCAD();
    const SvgCase& c = GetParam();
    test::TempDir dir;
    const std::string path = dir.file(std::string(c.name) + ".svg");
    test::write_file(path, c.svg);
    geometry::SvgOptions o;
    o.dpi = c.dpi;
    o.center = c.center;
    geometry::Polygon2d p;
    const Status st = geometry::read_svg_file(path, o, p);
    ASSERT_TRUE(st.ok) << st.to_string();
    const std::vector<Vec3> ours = extrude_points(p);
    const std::string scad = "linear_extrude(height = 1) import(file = \"" + path + "\"" + (c.args.empty() ? "" : ", " + c.args) + ");";
    const std::vector<Vec3> theirs = scad::openscad_mesh(dir, scad, c.name).vertices;
    ASSERT_FALSE(theirs.empty());
    EXPECT_TRUE(scad::same_point_set(ours, theirs));
}

INSTANTIATE_TEST_SUITE_P(Elements, SvgShapeTest, testing::ValuesIn(svg_cases()),
                         [](const testing::TestParamInfo<SvgCase>& info) { return std::string(info.param.name); });

// Malformed XML names its line; an unreadable file and an unstrokable line are errors.
TEST(SvgReader, BadXmlIsAnErrorNamingTheLine) {
    geometry::Polygon2d p;
    Status st = geometry::parse_svg("<svg>\n<rect width=\"1\" height=\"1\">\n</svg>\n", "bad.svg", {}, p);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, "bad.svg");
    EXPECT_EQ(st.where.line, 3);
    EXPECT_FALSE(geometry::read_svg_file("/nonexistent/x.svg", {}, p).ok);
    // A stroke beyond Clipper's integer range is refused, not converted with undefined behaviour.
    st = geometry::parse_svg(page("width=\"10mm\" height=\"10mm\"", "<line x1=\"0\" y1=\"0\" x2=\"1e300\" y2=\"0\"/>"),
                             "far.svg", {}, p);
    EXPECT_FALSE(st.ok);
}

// An external entity is never read: one naming a file whose content is a shape adds no shape,
// and one naming a FIFO nobody writes to does not block (the test finishing shows it).
TEST(SvgReader, ExternalEntitiesAreNeverRead) {
    test::TempDir dir;
    test::EntityTargets to;
    ASSERT_TRUE(test::make_entity_targets(dir, "<rect x=\"0\" y=\"0\" width=\"5\" height=\"5\"/>", to));
    const std::string doc = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg [\n<!ENTITY x SYSTEM \"" + to.file +
                            "\">\n<!ENTITY f SYSTEM \"" + to.fifo +
                            "\">\n]>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10mm\" height=\"10mm\">\n&x;\n&f;\n</svg>\n";
    geometry::Polygon2d p;
    const Status st = geometry::parse_svg(doc, "ent.svg", {}, p);
    EXPECT_TRUE(st.ok) << st.to_string();
    EXPECT_TRUE(p.empty());
}

// A stroke too wide for Clipper, not finite, or whose round joins would make billions of points
// is an error naming the file and the element's line, found before Clipper runs (no exception
// escapes, no gigabytes are made).
TEST(SvgReader, AbsurdStrokeWidthsAreLocatedErrors) {
    std::string zigzag = "0,0";
    for (int i = 1; i < 200; ++i) zigzag += " " + std::to_string(i) + "," + std::to_string(i % 2 * 10);
    const std::string cases[] = {
        "<polyline points=\"0,0 10,0\" stroke-width=\"1e15\"/>",
        "<polyline points=\"0,0 10,0\" stroke-width=\"inf\"/>",
        "<polyline points=\"0,0 10,0\" stroke-width=\"nan\"/>",
        "<polyline points=\"" + zigzag + "\" stroke-width=\"1e9\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>",
    };
    for (const std::string& c : cases) {
        SCOPED_TRACE(c.substr(0, 60));
        geometry::Polygon2d p;
        const Status st = geometry::parse_svg(page("width=\"10mm\" height=\"10mm\"", "\n" + c), "wide.svg", {}, p);
        EXPECT_FALSE(st.ok);
        EXPECT_EQ(st.where.file, "wide.svg");
        EXPECT_EQ(st.where.line, 4);
        EXPECT_NE(st.message.find("<polyline>"), std::string::npos) << st.message;
        EXPECT_TRUE(p.empty());
    }
    // The same zigzag with an ordinary width strokes.
    geometry::Polygon2d p;
    const Status st = geometry::parse_svg(
        page("width=\"10mm\" height=\"10mm\"",
             "<polyline points=\"" + zigzag + "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>"),
        "fine.svg", {}, p);
    EXPECT_TRUE(st.ok) << st.to_string();
    EXPECT_FALSE(p.empty());
}

// The whole path: an import of an SVG, one with a nested <svg> too, is evaluated in-process.
TEST(SvgImport, SvgLoadsWithoutOpenscadSubprocesses) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    test::write_file(dir.file("a.svg"), svg_cases()[0].svg);
    test::write_file(dir.file("b.svg"), page("width=\"10mm\" height=\"10mm\"", "<svg><rect width=\"1\" height=\"1\"/></svg>"));
    const std::string path = dir.file("m.scad");
    test::write_file(path, "linear_extrude(2) import(\"a.svg\");\n");
    test_support::expect_loads_in_process(path);
    test::write_file(path, "linear_extrude(2) import(\"b.svg\");\n");
    test_support::expect_loads_in_process(path, 1);
}

// .csg input takes the same in-process evaluation (no openscad involved at all: no export either).
TEST(SvgImport, NestedSvgInCsgInputIsEvaluatedInProcess) {
    test::TempDir dir;
    test::write_file(dir.file("b.svg"), page("width=\"10mm\" height=\"10mm\"", "<svg><rect width=\"1\" height=\"1\"/></svg>"));
    test::write_file(dir.file("m.csg"), "linear_extrude(height = 2, center = false, convexity = 1, scale = [1, 1], $fn = 0, "
                                        "$fa = 12, $fs = 2) {\n\timport(file = \"b.svg\", layer = \"\", origin = [0, 0], "
                                        "scale = 1, convexity = 1, $fn = 0, $fa = 12, $fs = 2, timestamp = 0);\n}\n");
    test_support::expect_loads_in_process(dir.file("m.csg"), 1);
}

}  // namespace
