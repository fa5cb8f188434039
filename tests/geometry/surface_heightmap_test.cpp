// surface() against the real openscad 2021.01: the same vertices for .dat and PNG height maps
// (centred, inverted, ragged, cut short by a bad value), a closed outward solid, and its volume
// against the prisms under the top's triangles summed independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <png.h>

#include "core/frame.h"
#include "core/frame_io.h"
#include "geometry/polyhedron.h"
#include "geometry/surface_heightmap.h"
#include "openscad_oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::geometry;
namespace scad = csgray::test::scad;

namespace {

using scad::volume;

// openscad's mesh of surface(file, ...) with `args` after the file name.
TriangleMesh openscad_surface(const test::TempDir& dir, const std::string& file, const std::string& args,
                              const std::string& name) {
    return scad::openscad_mesh(dir, "surface(file = \"" + file + "\"" + args + ");", name);
}

void expect_closed_outward(const TriangleMesh& m) {
    const EdgeReport e = check_edges(m.triangles);
    EXPECT_TRUE(e.closed()) << e.boundary << " open, " << e.nonmanifold << " non-manifold";
    EXPECT_EQ(e.misoriented, 0u);
    EXPECT_GT(volume(m), 0);
    for (const auto& t : m.triangles) {
        const Vec3 n = cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]);
        EXPECT_GT(length(n), 0) << "a triangle of no area";
    }
}

void expect_same_vertices(const TriangleMesh& ours, const TriangleMesh& theirs) {
    scad::expect_same_vertices(ours.vertices, theirs.vertices, 1e-6 * scad::coordinate_scale(theirs.vertices, 1));
    EXPECT_NEAR(volume(ours), volume(theirs), 1e-6 * std::fabs(volume(ours)));
}

// The volume above the base: 4 triangles of area 1/4 per cell, each a prism to its mean height.
double prism_volume(const std::vector<std::vector<double>>& z) {
    double lowest = 0;
    for (const auto& row : z)
        for (double v : row) lowest = std::min(lowest, v - 1);
    double sum = 0;
    for (size_t i = 1; i < z.size(); ++i)
        for (size_t j = 1; j < z[i].size(); ++j) {
            const double a = z[i - 1][j - 1], b = z[i - 1][j], c = z[i][j - 1], d = z[i][j];
            const double m = (a + b + c + d) / 4;
            for (double h : {(a + b + m) / 3, (b + d + m) / 3, (d + c + m) / 3, (c + a + m) / 3}) sum += 0.25 * (h - lowest);
        }
    return sum;
}

TEST(SurfaceHeightmap, DatMatchesOpenscad) {
    test::TempDir dir;
    const std::string dat = dir.file("h.dat");
    test::write_file(dat, "# a height map\n  1 2.5 3 0\n\n4\t-1 2 7   \n# more\n0.5 1e0 -2 3\n");
    const std::vector<std::vector<double>> z = {{1, 2.5, 3, 0}, {4, -1, 2, 7}, {0.5, 1, -2, 3}};
    for (bool center : {false, true}) {
        SCOPED_TRACE(center ? "centred" : "not centred");
        SurfaceOptions options;
        options.center = center;
        TriangleMesh ours;
        Status st = read_surface_file(dat, options, ours);
        ASSERT_TRUE(st.ok) << st.to_string();
        expect_closed_outward(ours);
        // Grid, centres and base ring.
        EXPECT_EQ(ours.vertices.size(), 12u + 6u + 10u);
        EXPECT_NEAR(volume(ours), prism_volume(z), 1e-9 * prism_volume(z));
        Box box;
        for (const Vec3& v : ours.vertices) box.expand(v);
        EXPECT_EQ(box.min.z, -3.0);  // min(0, lowest - 1)
        EXPECT_EQ(box.min.x, center ? -1.5 : 0.0);
        EXPECT_EQ(box.max.y, center ? 1.0 : 2.0);
        if (!test::have_openscad()) continue;
        expect_same_vertices(ours, openscad_surface(dir, dat, center ? ", center = true" : "", center ? "c" : "n"));
    }
}

TEST(SurfaceHeightmap, RaggedAndBadValuesAsOpenscad) {
    test::TempDir dir;
    // A short line's missing cells are 0; a bad token ends the data (values before it kept).
    const std::string dat = dir.file("r.dat");
    test::write_file(dat, "5 -6 7\n8\n9 10 x 12\n13 14 15\n");
    Heightmap map;
    Diagnostics diags;
    ASSERT_TRUE(parse_heightmap_dat(test::read_file(dat), dat, map, &diags).ok);
    EXPECT_EQ(map.lines, 3);
    EXPECT_EQ(map.columns, 3);
    EXPECT_EQ(map.z, (std::vector<double>{5, -6, 7, 8, 0, 0, 9, 10, 0}));
    ASSERT_EQ(diags.size(), 1u);
    EXPECT_EQ(diags[0].where.line, 3);
    TriangleMesh ours;
    ASSERT_TRUE(read_surface_file(dat, {}, ours).ok);
    expect_closed_outward(ours);
    // No warning for a bad token on a last line without newline (OpenSCAD's stream is at its end).
    diags.clear();
    ASSERT_TRUE(parse_heightmap_dat("1 2\n3 4\nend", "t.dat", map, &diags).ok);
    EXPECT_TRUE(diags.empty());
    EXPECT_EQ(map.lines, 2);
    if (!test::have_openscad()) return;
    expect_same_vertices(ours, openscad_surface(dir, dat, "", "r"));

    // Heights >= 1 and a short line: OpenSCAD's base is at 0 (the missing cells left out of its
    // minimum), where those cells sit too.
    const std::string low = dir.file("low.dat");
    test::write_file(low, "5 6 7\n8\n");
    ASSERT_TRUE(read_surface_file(low, {}, ours).ok);
    Box a, b;
    for (const Vec3& v : ours.vertices) a.expand(v);
    for (const Vec3& v : openscad_surface(dir, low, "", "low").vertices) b.expand(v);
    EXPECT_EQ(a.min.z, 0.0);
    EXPECT_EQ(b.min.z, 0.0);
}

TEST(SurfaceHeightmap, PngMatchesOpenscad) {
    test::TempDir dir;
    const std::string png = dir.file("h.png");
    Frame f;
    f.resize(4, 3);
    const Rgb8 colors[12] = {{0, 0, 0},     {255, 255, 255}, {255, 0, 0},  {0, 255, 0},  {0, 0, 255}, {10, 200, 30},
                             {128, 128, 128}, {1, 2, 3},    {250, 10, 99}, {77, 77, 77}, {0, 40, 0},  {200, 1, 60}};
    for (int i = 0; i < 12; ++i) f.color[size_t(i)] = colors[i];
    ASSERT_TRUE(write_png(png, f).ok);
    Heightmap map;
    ASSERT_TRUE(parse_heightmap_png(test::read_file(png), png, false, map).ok);
    ASSERT_EQ(map.lines, 3);
    ASSERT_EQ(map.columns, 4);
    // The image's top row (y = 0) is the grid's last line; luminance by OpenSCAD's weights.
    const Rgb8 c = colors[1];
    EXPECT_DOUBLE_EQ(map.at(2, 1), 100.0 / 255 * (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b));
    EXPECT_DOUBLE_EQ(map.at(0, 3), 100.0 / 255 * (0.2126 * 200 + 0.7152 * 1 + 0.0722 * 60));
    for (bool invert : {false, true}) {
        SCOPED_TRACE(invert ? "inverted" : "plain");
        SurfaceOptions options;
        options.invert = invert;
        options.center = invert;
        TriangleMesh ours;
        ASSERT_TRUE(read_surface_file(png, options, ours).ok);
        expect_closed_outward(ours);
        if (!test::have_openscad()) continue;
        expect_same_vertices(ours, openscad_surface(dir, png, invert ? ", invert = true, center = true" : "",
                                                    invert ? "pi" : "pn"));
    }
}

// A PNG written with libpng's classic API: `depth`-bit samples of `color_type`, rows top first.
std::string encode_png(int width, int height, int depth, int color_type, const std::vector<uint8_t>& samples,
                       const std::vector<png_color>& palette = {}) {
    std::string out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return "";
    }
    png_set_write_fn(png, &out, [](png_structp p, png_bytep d, png_size_t n) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(d), n);
    }, nullptr);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), depth, color_type, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!palette.empty()) png_set_PLTE(png, info, palette.data(), int(palette.size()));
    png_write_info(png, info);
    const size_t row = samples.size() / size_t(height);
    for (int y = 0; y < height; ++y) png_write_row(png, samples.data() + size_t(y) * row);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

TEST(SurfaceHeightmap, GreyAndPalettePngsDecodeAsOpenscads) {
    test::TempDir dir;
    // 16-bit grey (big-endian samples): lodepng keeps the high byte, in R, G and B alike.
    const std::vector<uint8_t> grey = {0x12, 0xff, 0xa0, 0x01, 0x00, 0x80, 0xff, 0xff, 0x33, 0x44, 0x7f, 0x00};
    const std::string grey_png = dir.file("g.png"), pal_png = dir.file("p.png");
    test::write_file(grey_png, encode_png(3, 2, 16, PNG_COLOR_TYPE_GRAY, grey));
    Heightmap map;
    ASSERT_TRUE(parse_heightmap_png(test::read_file(grey_png), grey_png, false, map).ok);
    ASSERT_EQ(map.lines, 2);
    ASSERT_EQ(map.columns, 3);
    EXPECT_DOUBLE_EQ(map.at(1, 0), 100.0 / 255 * (0.2126 * 0x12 + 0.7152 * 0x12 + 0.0722 * 0x12));
    // 2-bit palette.
    const std::vector<png_color> palette = {{0, 0, 0}, {255, 0, 0}, {10, 250, 40}, {90, 90, 200}};
    test::write_file(pal_png, encode_png(4, 2, 2, PNG_COLOR_TYPE_PALETTE, {0x1b, 0xe4}, palette));
    ASSERT_TRUE(parse_heightmap_png(test::read_file(pal_png), pal_png, false, map).ok);
    EXPECT_DOUBLE_EQ(map.at(1, 2), 100.0 / 255 * (0.2126 * 10 + 0.7152 * 250 + 0.0722 * 40));  // index 2 of 0b00011011
    CSGRAY_REQUIRE_OPENSCAD();
    for (const std::string& file : {grey_png, pal_png}) {
        SCOPED_TRACE(file);
        TriangleMesh ours;
        ASSERT_TRUE(read_surface_file(file, {}, ours).ok);
        expect_closed_outward(ours);
        expect_same_vertices(ours, openscad_surface(dir, file, "", file == grey_png ? "g" : "p"));
    }
}

TEST(SurfaceHeightmap, SmallAndBadInput) {
    Heightmap map;
    TriangleMesh m;
    // One line: only walls of no volume in OpenSCAD; nothing here.
    ASSERT_TRUE(parse_heightmap_dat("1 2 3\n", "a.dat", map).ok);
    ASSERT_TRUE(surface_mesh(map, false, m).ok);
    EXPECT_TRUE(m.triangles.empty());
    ASSERT_TRUE(parse_heightmap_dat("", "a.dat", map).ok);
    ASSERT_TRUE(surface_mesh(map, false, m).ok);
    EXPECT_TRUE(m.triangles.empty());
    // 2 x 2: the smallest solid.
    ASSERT_TRUE(parse_heightmap_dat("1 1\n1 1\n", "a.dat", map).ok);
    ASSERT_TRUE(surface_mesh(map, false, m).ok);
    expect_closed_outward(m);
    EXPECT_NEAR(volume(m), 1.0, 1e-12);

    Status st = parse_heightmap_dat("1 2\n3 nan\n", "a.dat", map);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.line, 2);
    EXPECT_FALSE(parse_heightmap_dat("1 inf\n", "a.dat", map).ok);
    // A hexadecimal token is no number to OpenSCAD: the data stops before it.
    ASSERT_TRUE(parse_heightmap_dat("1 2\n0x10 4\n", "a.dat", map).ok);
    EXPECT_EQ(map.lines, 1);
    // One long line and many short ones: a huge grid from a small file, refused before allocating.
    std::string ragged(200000, ' ');
    for (size_t i = 0; i < ragged.size(); i += 2) ragged[i] = '1';
    ragged += "\n";
    for (int i = 0; i < 200000; ++i) ragged += "1\n";
    st = parse_heightmap_dat(ragged, "big.dat", map);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("--max-triangles"), std::string::npos) << st.message;
    // Damaged PNG data.
    EXPECT_FALSE(parse_heightmap_png(std::string("\x89PNG\r\n\x1a\n garbage", 17), "x.png", false, map).ok);
    EXPECT_FALSE(read_surface_file("/nonexistent/h.dat", {}, m).ok);
    // A map whose size does not match its values.
    map = {};
    map.lines = 3, map.columns = 3;
    EXPECT_FALSE(surface_mesh(map, false, m).ok);
}

}  // namespace
