// The DXF, SVG, AMF and 3MF (model part) readers on damaged input: files mutated at random (fixed seeds) by byte
// flips, deleted and duplicated lines and cut tails read to a result or an error naming the file,
// never a crash or a hang. The expected behaviour is "a Status", so nothing is compared with openscad.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "exporters/freecad/zip_archive.h"
#include "geometry/amf_reader.h"
#include "geometry/dxf_reader.h"
#include "geometry/svg_reader.h"
#include "geometry/threemf_reader.h"
#include "test_helpers.h"

using namespace csgray;

namespace {

std::string mutate(std::string s, std::mt19937& rng) {
    const int edits = 1 + int(rng() % 6);
    for (int e = 0; e < edits && !s.empty(); ++e) {
        const size_t at = rng() % s.size();
        switch (rng() % 5) {
        case 0: s[at] = char(rng() % 256); break;
        case 1: s.insert(at, std::string(1, "-0.e9\n<>/\"x"[rng() % 11])); break;
        case 2: {
            const size_t end = s.find('\n', at);
            s.erase(at, end == std::string::npos ? std::string::npos : end - at + 1);
            break;
        }
        case 3: {
            const size_t end = std::min(s.size(), at + 1 + rng() % 200);
            s.insert(at, s.substr(at, end - at));
            break;
        }
        default: s.resize(at); break;
        }
    }
    return s;
}

// A few hundred mutations of `base`; `parse` must come back each time with a Status naming `name`
// when it is an error.
template <class Parse>
void survive(const std::string& base, const std::string& name, uint32_t seed, Parse parse) {
    std::mt19937 rng(seed);
    Limits limits;
    limits.mesh_triangles = 200000;  // small, so a mutated $fn-like count is refused fast
    for (int i = 0; i < 300; ++i) {
        const std::string text = mutate(base, rng);
        const Status st = parse(text, limits);
        if (!st.ok) {
            EXPECT_EQ(st.where.file, name) << st.to_string();
        }
    }
}

TEST(ImportReaders, MutatedDxfSvgAmf3mfNeverCrash) {
    const std::string dxf_path = "/usr/share/openscad/examples/Old/example009.dxf";
    std::string dxf = std::filesystem::exists(dxf_path) ? test::read_file(dxf_path)
                                                        : "0\nSECTION\n2\nENTITIES\n0\nCIRCLE\n8\n0\n10\n1\n20\n2\n40\n3\n0\nENDSEC\n0\nEOF\n";
    survive(dxf, "m.dxf", 1, [](const std::string& t, const Limits& l) {
        geometry::DxfOptions o;
        o.limits = l;
        geometry::Polygon2d p;
        return geometry::parse_dxf(t, "m.dxf", o, p);
    });
    const std::string svg =
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"80mm\" viewBox=\"0 0 100 80\">"
        "<g transform=\"translate(5,5) rotate(10)\"><rect x=\"1\" y=\"2\" width=\"30\" height=\"20\" rx=\"4\"/>"
        "<path d=\"M10,10 C20,0 30,20 40,10 S60,0 70,10 Q80,20 90,10 T95,30 A10,5 20 1,0 60,60 Z M5,70 L20,75\" "
        "stroke-width=\"2\"/></g><polyline points=\"1,1 5,9 9,1\"/><circle cx=\"50\" cy=\"50\" r=\"9\"/>"
        "<g transform=\"scale(2)\"><svg width=\"20mm\" height=\"10mm\" viewBox=\"0 0 4 2\"><rect width=\"1\" height=\"1\"/>"
        "</svg><ellipse cx=\"3\" cy=\"3\" rx=\"2\" ry=\"1\"/></g><rect x=\"5\" y=\"5\" width=\"2\" height=\"2\"/></svg>";
    survive(svg, "m.svg", 2, [](const std::string& t, const Limits& l) {
        geometry::SvgOptions o;
        o.limits = l;
        geometry::Polygon2d p;
        return geometry::parse_svg(t, "m.svg", o, p);
    });
    std::string amf = "<?xml version=\"1.0\"?><amf><object id=\"0\"><mesh><vertices>";
    for (int c = 0; c < 8; ++c)
        amf += "<vertex><coordinates><x>" + std::to_string(c & 1) + "</x><y>" + std::to_string((c >> 1) & 1) + "</y><z>" +
               std::to_string((c >> 2) & 1) + "</z></coordinates></vertex>";
    amf += "</vertices><volume>";
    for (int k = 0; k < 12; ++k)
        amf += "<triangle><v1>" + std::to_string(k % 8) + "</v1><v2>" + std::to_string((k + 1) % 8) + "</v2><v3>" +
               std::to_string((k + 3) % 8) + "</v3></triangle>";
    amf += "</volume></mesh></object></amf>";
    survive(amf, "m.amf", 3, [](const std::string& t, const Limits& l) {
        std::vector<TriangleMesh> out;
        return geometry::parse_amf(t, "m.amf", l, out);
    });
    std::string model = "<?xml version=\"1.0\"?><model xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">"
                        "<resources><object id=\"1\" type=\"model\"><mesh><vertices>";
    for (int c = 0; c < 8; ++c)
        model += "<vertex x=\"" + std::to_string(c & 1) + "\" y=\"" + std::to_string((c >> 1) & 1) + "\" z=\"" +
                 std::to_string((c >> 2) & 1) + "\"/>";
    model += "</vertices><triangles>";
    for (int k = 0; k < 12; ++k)
        model += "<triangle v1=\"" + std::to_string(k % 8) + "\" v2=\"" + std::to_string((k + 1) % 8) + "\" v3=\"" +
                 std::to_string((k + 3) % 8) + "\"/>";
    model += "</triangles></mesh></object></resources><build><item objectid=\"1\"/></build></model>";
    survive(model, "m.model", 4, [](const std::string& t, const Limits& l) {
        std::vector<TriangleMesh> out;
        return geometry::parse_3mf_model(t, "m.model", l, out);
    });
}

// A zipped AMF (OpenSCAD's AmfImporterZIP) mutated as bytes: the archive's headers, sizes, CRC and
// deflated data damaged, cut or doubled; each read comes back, an error naming the file or its
// entry ("path:entry").
TEST(ImportReaders, MutatedZippedAmfNeverCrashes) {
    std::string amf = "<?xml version=\"1.0\"?><amf><object id=\"0\"><mesh><vertices>";
    for (int c = 0; c < 8; ++c)
        amf += "<vertex><coordinates><x>" + std::to_string(c & 1) + "</x><y>" + std::to_string((c >> 1) & 1) + "</y><z>" +
               std::to_string((c >> 2) & 1) + "</z></coordinates></vertex>";
    amf += "</vertices><volume>";
    for (int k = 0; k < 12; ++k)
        amf += "<triangle><v1>" + std::to_string(k % 8) + "</v1><v2>" + std::to_string((k + 1) % 8) + "</v2><v3>" +
               std::to_string((k + 3) % 8) + "</v3></triangle>";
    amf += "</volume></mesh></object></amf>";
    std::string zip;
    ASSERT_TRUE(exporters::freecad::zip_archive({{"z.amf", amf}, {"notes.txt", "x"}}, zip).ok);
    test::TempDir dir;
    const std::string path = dir.file("z.amf");
    std::mt19937 rng(5);
    Limits limits;
    limits.mesh_triangles = 200000;
    int errors = 0;
    for (int i = 0; i < 300; ++i) {
        test::write_file(path, mutate(zip, rng));
        std::vector<TriangleMesh> out;
        const Status st = geometry::read_amf_file(path, limits, out);
        if (st.ok) continue;
        ++errors;
        EXPECT_EQ(st.where.file.rfind(path, 0), 0u) << st.to_string();
        EXPECT_TRUE(out.empty());
    }
    EXPECT_GT(errors, 0);  // the mutations do reach the zip layer's errors
}

}  // namespace
