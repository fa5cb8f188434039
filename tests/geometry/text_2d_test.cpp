// geometry/text_2d: text() outlines judged against the real openscad 2021.01. openscad only ever
// exports the union of the glyphs (Clipper at 2^16 units, then CleanPolygon), so its points are
// ours truncated to that grid, less the points CleanPolygon drops as (nearly) collinear. Each case
// is exported twice: linear_extrude(1) as binary STL, whose float corners at z = 0 carry the
// union's points to ~4e-6 (the 2D formats print 6 digits), and as 2D SVG, the path itself.
// Areas: the union's, integrated on the same scanlines from its triangles or loops and from our
// outlines with non-zero fill, and exactly our signed-area sum where nothing overlaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <utility>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "geometry/font_lookup.h"
#include "geometry/text_2d.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::geometry;

namespace {

struct Case {
    const char* name;
    TextParams params;  // direction/script "" are not passed to openscad: it detects them, as we must
    bool overlap_free = true;  // no glyph or contour overlaps another: the union's area is our area sum
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string scad_call(const TextParams& p) {
    std::string s = "text(" + quoted(p.text) + ", size=" + num(p.size) + ", font=" + quoted(p.font) +
                    ", halign=" + quoted(p.halign) + ", valign=" + quoted(p.valign) + ", spacing=" + num(p.spacing) +
                    ", language=" + quoted(p.language);
    if (!p.direction.empty()) s += ", direction=" + quoted(p.direction);
    if (!p.script.empty()) s += ", script=" + quoted(p.script);
    return s + ", $fn=" + num(p.fn) + ", $fa=" + num(p.fa) + ", $fs=" + num(p.fs) + ");\n";
}

TextParams params(std::string text, double size = 10) {
    TextParams p;
    p.text = std::move(text);
    p.size = size;
    p.direction = "";
    p.script = "";
    return p;
}

struct Pt {
    double x, y;
};

// The z = 0 corners and the area of the z = 0 triangles (the extrusion's bottom cap, the union).
bool read_bottom(const std::string& bytes, std::vector<Pt>& points, double& area) {
    if (bytes.size() < 84) return false;
    uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() < 84 + size_t(n) * 50) return false;
    area = 0;
    for (uint32_t t = 0; t < n; ++t) {
        float f[12];
        std::memcpy(f, bytes.data() + 84 + size_t(t) * 50, sizeof f);
        const float* v = f + 3;
        if (v[2] != 0 || v[5] != 0 || v[8] != 0) continue;
        area += std::abs((double(v[3]) - v[0]) * (double(v[7]) - v[1]) - (double(v[4]) - v[1]) * (double(v[6]) - v[0])) / 2;
        for (int k = 0; k < 3; ++k) points.push_back({v[3 * k], v[3 * k + 1]});
    }
    return true;
}

// The SVG path's loops ("M x,y L x,y ... z", y negated), as openscad's export_svg writes them.
std::vector<std::vector<Pt>> read_svg(const std::string& svg) {
    std::vector<std::vector<Pt>> loops;
    size_t d = svg.find("d=\"");
    if (d == std::string::npos) return loops;
    std::istringstream in(svg.substr(d + 3, svg.find('"', d + 3) - d - 3));
    std::string tok;
    while (in >> tok) {
        if (tok == "M") loops.emplace_back();
        if (tok == "M" || tok == "L") {
            std::string xy;
            in >> xy;
            const size_t comma = xy.find(',');
            if (loops.empty() || comma == std::string::npos) return {};
            loops.back().push_back({std::stod(xy.substr(0, comma)), -std::stod(xy.substr(comma + 1))});
        }
    }
    return loops;
}

double signed_area(const std::vector<Pt>& loop) {
    double a = 0;
    for (size_t i = 0; i < loop.size(); ++i) {
        const Pt& p = loop[i];
        const Pt& q = loop[(i + 1) % loop.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return a / 2;
}

// ClipperUtils::fromOutline2d: v * 2^16 converted to an integer (truncated), and back.
Pt clipper_grid(const Vec2& v) {
    return {double(int64_t(v.x * 65536.0)) / 65536.0, double(int64_t(v.y * 65536.0)) / 65536.0};
}

double dist(Pt a, Pt b) { return std::hypot(a.x - b.x, a.y - b.y); }

double dist_to_segment(Pt p, Pt a, Pt b) {
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    return dist(p, {a.x + t * dx, a.y + t * dy});
}

bool near_any(const std::vector<Pt>& set, Pt p, double tol) {
    return std::any_of(set.begin(), set.end(), [&](const Pt& q) { return dist(p, q) <= tol; });
}

double dist_to_outlines(Pt p, const std::vector<std::vector<Pt>>& loops, size_t skip) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t l = 0; l < loops.size(); ++l) {
        if (l == skip) continue;
        const auto& o = loops[l];
        for (size_t i = 0; i < o.size(); ++i) best = std::min(best, dist_to_segment(p, o[i], o[(i + 1) % o.size()]));
    }
    return best;
}

int winding(Pt p, const std::vector<std::vector<Pt>>& loops, size_t skip) {
    int w = 0;
    for (size_t l = 0; l < loops.size(); ++l) {
        if (l == skip) continue;
        const auto& o = loops[l];
        for (size_t i = 0; i < o.size(); ++i) {
            const Pt a = o[i], b = o[(i + 1) % o.size()];
            const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
            if (a.y <= p.y && b.y > p.y && side > 0) ++w;
            if (a.y > p.y && b.y <= p.y && side < 0) --w;
        }
    }
    return w;
}

// Openscad's union, as its points, its boundary segments and its inside.
struct Union {
    std::vector<Pt> points;
    std::vector<std::pair<Pt, Pt>> boundary;
    std::function<bool(Pt)> inside;
};

double dist_to_boundary(Pt p, const Union& u) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : u.boundary) best = std::min(best, dist_to_segment(p, a, b));
    return best;
}

// Openscad's union points against ours. Each of its points is one of ours (within tol) or, where
// glyphs or a glyph's own contours overlap (joined Arabic, DejaVu's "x"), a crossing on our
// outlines. Each point of ours that it lacks is either strictly inside its union (swallowed by an
// overlap) or on its boundary (CleanPolygon's near-collinear removal, 2^-16 sqrt(2) a step, or a
// corner on another glyph's edge; 1e-4 leaves room for a few removals in a row).
void expect_same_points(const Union& theirs, const std::vector<std::vector<Pt>>& ours, double tol, const char* what) {
    std::vector<Pt> all;
    for (const auto& o : ours) all.insert(all.end(), o.begin(), o.end());
    size_t stray = 0, off = 0, kept = 0;
    for (const Pt& p : theirs.points)
        if (!near_any(all, p, tol) && dist_to_outlines(p, ours, size_t(-1)) > tol && stray++ < 5)
            ADD_FAILURE() << what << ": openscad point (" << p.x << ", " << p.y << ") is not on our outlines";
    EXPECT_EQ(stray, 0u) << what;
    for (const Pt& p : all) {
        if (near_any(theirs.points, p, tol)) {
            ++kept;
            continue;
        }
        const double d = dist_to_boundary(p, theirs);
        if (d < 1e-4 || (d > tol && theirs.inside(p))) continue;
        if (off++ < 5)
            ADD_FAILURE() << what << ": our point (" << p.x << ", " << p.y << ") is " << d
                          << " from openscad's outline and not inside it";
    }
    EXPECT_EQ(off, 0u) << what;
    EXPECT_GT(kept, all.size() / 2) << what;
}

// The union's area by the midpoint rule on `lines` scanlines: the length where the winding number
// is not zero. Both sides are integrated on the same lines, so the rule's own error, which comes
// from where the outlines bend, is the same on both and cancels.
struct Scan {
    double y0, h;
    int lines;
};

double scan_area(const std::vector<std::vector<Pt>>& loops, const Scan& s) {
    double area = 0;
    std::vector<std::pair<double, int>> hits;
    for (int k = 0; k < s.lines; ++k) {
        const double y = s.y0 + (k + 0.5) * s.h;
        hits.clear();
        for (const auto& o : loops)
            for (size_t i = 0; i < o.size(); ++i) {
                const Pt a = o[i], b = o[(i + 1) % o.size()];
                if ((a.y <= y) == (b.y <= y)) continue;
                hits.push_back({a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x), b.y > a.y ? 1 : -1});
            }
        std::sort(hits.begin(), hits.end());
        int w = 0;
        for (size_t i = 0; i < hits.size(); ++i) {
            if (w != 0) area += (hits[i].first - hits[i - 1].first) * s.h;
            w += hits[i].second;
        }
    }
    return area;
}

class TextVsOpenscad : public ::testing::TestWithParam<Case> {};

TEST_P(TextVsOpenscad, SamePointsAndArea) {
    CSGRAY_REQUIRE_OPENSCAD();
    const TextParams& p = GetParam().params;
    Polygon2d ours;
    std::vector<std::string> warnings;
    Status st = text_2d(p, ours, &warnings);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_FALSE(ours.empty());
    EXPECT_FALSE(ours.sanitized);

    std::vector<std::vector<Pt>> grid;  // ours as Clipper sees them
    double our_area = 0, perimeter = 0;
    size_t our_points = 0;
    for (const Outline2d& o : ours.outlines) {
        std::vector<Pt> loop;
        for (const Vec2& v : o.points) loop.push_back(clipper_grid(v));
        our_area += signed_area(loop);
        for (size_t i = 0; i < loop.size(); ++i) perimeter += dist(loop[i], loop[(i + 1) % loop.size()]);
        our_points += loop.size();
        grid.push_back(std::move(loop));
    }
    our_area = std::abs(our_area);

    test::TempDir dir;
    const std::string scad = dir.file("t.scad"), stl = dir.file("t.stl"), svg_scad = dir.file("s.scad"),
                      svg = dir.file("s.svg");
    test::write_file(scad, "linear_extrude(height = 1) " + scad_call(p));
    test::write_file(svg_scad, scad_call(p));
    std::string log;
    ASSERT_EQ(test::run_command("openscad --export-format binstl -o " + stl + " " + scad, &log), 0) << log;
    ASSERT_EQ(test::run_command("openscad -o " + svg + " " + svg_scad, &log), 0) << log;

    std::vector<Pt> bottom;
    double stl_area = 0;
    ASSERT_TRUE(read_bottom(test::read_file(stl), bottom, stl_area));
    ASSERT_FALSE(bottom.empty());
    std::vector<Pt> distinct;
    for (const Pt& q : bottom)
        if (!near_any(distinct, q, 1e-9)) distinct.push_back(q);
    EXPECT_LE(distinct.size(), our_points);
    Union stl_union;
    stl_union.points = distinct;
    {
        // The cap's boundary: the edges of one triangle only.
        std::map<std::pair<std::pair<float, float>, std::pair<float, float>>, int> edges;
        auto key = [](Pt a, Pt b) {
            std::pair<float, float> u{float(a.x), float(a.y)}, v{float(b.x), float(b.y)};
            return u < v ? std::make_pair(u, v) : std::make_pair(v, u);
        };
        for (size_t t = 0; t + 2 < bottom.size(); t += 3)
            for (int e = 0; e < 3; ++e) ++edges[key(bottom[t + e], bottom[t + (e + 1) % 3])];
        for (const auto& [k, n] : edges)
            if (n == 1) stl_union.boundary.push_back({{k.first.first, k.first.second}, {k.second.first, k.second.second}});
    }
    stl_union.inside = [&](Pt p) {
        for (size_t t = 0; t + 2 < bottom.size(); t += 3) {
            const Pt a = bottom[t], b = bottom[t + 1], c = bottom[t + 2];
            const double d1 = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
            const double d2 = (c.x - b.x) * (p.y - b.y) - (p.x - b.x) * (c.y - b.y);
            const double d3 = (a.x - c.x) * (p.y - c.y) - (p.x - c.x) * (a.y - c.y);
            if ((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0)) return true;
        }
        return false;
    };
    expect_same_points(stl_union, grid, 1e-5, "stl");
    // The bottom cap's triangles, each a loop of its own: they do not overlap, so its winding
    // count is the union's.
    double ymin = 1e300, ymax = -1e300;
    for (const auto& l : grid)
        for (const Pt& q : l) ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y);
    const Scan scan{ymin - 1e-3, (ymax - ymin + 2e-3) / 2000, 2000};
    std::vector<std::vector<Pt>> triangles;
    for (size_t t = 0; t + 2 < bottom.size(); t += 3) triangles.push_back({bottom[t], bottom[t + 1], bottom[t + 2]});
    const double our_union = scan_area(grid, scan);
    const double area_tol = 3e-5 * perimeter + 1e-9;  // CleanPolygon's and float's displacement of the boundary
    EXPECT_NEAR(scan_area(triangles, scan), our_union, area_tol);
    EXPECT_NEAR(stl_area, our_union, 0.01 * stl_area);  // the midpoint rule itself, loosely
    if (GetParam().overlap_free) {
        EXPECT_NEAR(stl_area, our_area, area_tol);  // exactly, where nothing overlaps
    }

    const auto loops = read_svg(test::read_file(svg));
    ASSERT_FALSE(loops.empty());
    std::vector<Pt> svg_points;
    for (const auto& l : loops) svg_points.insert(svg_points.end(), l.begin(), l.end());
    double extent = 0;
    for (const Pt& q : svg_points) extent = std::max({extent, std::abs(q.x), std::abs(q.y)});
    // Six significant digits: half a unit in the sixth digit of the largest coordinate.
    const double svg_tol = std::max(1e-5, extent * 5e-6);
    Union svg_union;
    svg_union.points = svg_points;
    for (const auto& l : loops)
        for (size_t i = 0; i < l.size(); ++i) svg_union.boundary.push_back({l[i], l[(i + 1) % l.size()]});
    svg_union.inside = [&](Pt p) { return winding(p, loops, size_t(-1)) != 0; };
    expect_same_points(svg_union, grid, svg_tol, "svg");
    EXPECT_NEAR(scan_area(loops, scan), our_union, area_tol + svg_tol * perimeter);
}

std::vector<Case> cases() {
    std::vector<Case> c;
    {
        TextParams p = params("Hello, W0rld", 7);
        p.halign = "center", p.valign = "center", p.spacing = 1.1, p.fn = 8;
        c.push_back({"BriefExample", p});
    }
    c.push_back({"DefaultFontAndFacets", params("OpenSCAD g&j? AV To")});
    {
        TextParams p = params("Bold Italic", 5.5);
        p.font = "DejaVu Serif:style=Bold Italic", p.halign = "right", p.valign = "top";
        c.push_back({"SerifBoldItalicRightTop", p});
    }
    {
        TextParams p = params("mono {x}", 3);
        p.font = "DejaVu Sans Mono", p.valign = "bottom", p.fn = 40, p.spacing = 0.8;
        c.push_back({"MonoBottomFn40", p, false});
    }
    {
        TextParams p = params("Ttb", 6);
        p.direction = "ttb", p.halign = "center", p.valign = "center";
        c.push_back({"TopToBottom", p});
    }
    {
        TextParams p = params("abc", 4);
        p.direction = "rtl", p.halign = "right";
        c.push_back({"RightToLeftLatin", p});
    }
    {
        TextParams p = params("\u05e9\u05dc\u05d5\u05dd \u05e2\u05d5\u05dc\u05dd", 8);  // Hebrew: detected rtl
        p.font = "DejaVu Sans";
        c.push_back({"Hebrew", p});
    }
    {
        TextParams p = params("\u0645\u0631\u062d\u0628\u0627", 9);  // Arabic: joined forms
        p.font = "DejaVu Sans", p.valign = "center";
        c.push_back({"Arabic", p, false});
    }
    c.push_back({"MixedScriptsNoDetection", params("\u041f\u0440\u0438\u0432\u0435\u0442 \u03a9\u03bc\u03ad\u03b3\u03b1", 5)});
    c.push_back({"RunicInvalidDirection", params("\u16a0\u16a2 \u16a6", 7), false});  // no horizontal direction
    c.push_back({"DigitsOnlyNoScript", params("12:30", 6)});
    {
        TextParams p = params("fallback", 6);
        p.font = "NoSuchFont:style=Bold";
        c.push_back({"MissingFontFallsBack", p});
    }
    {
        TextParams p = params("TeX", 12);
        p.font = "cmr10";
        c.push_back({"LyxCmr10", p});
    }
    {
        TextParams p = params("small", 0.5);
        p.fa = 5, p.fs = 0.1;
        c.push_back({"SmallFaFs", p});
    }
    {
        TextParams p = params("neg", -5);
        c.push_back({"NegativeSize", p});
    }
    {
        TextParams p = params("office", 10);
        p.direction = "ltr", p.script = "latn", p.language = "en";  // as the .csg export prints them
        c.push_back({"CsgFormLigatures", p});
    }
    return c;
}

INSTANTIATE_TEST_SUITE_P(Cases, TextVsOpenscad, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(Text2d, SegmentsFollowTextModule) {
    // max(floor(fragments / 8) + 1, 2), fragments from the size with $fa/$fs not clamped.
    EXPECT_EQ(text_segments(10, 0, 2, 12), 4);     // min(30, 31.4) -> 30
    EXPECT_EQ(text_segments(7, 8, 2, 12), 2);      // 8 / 8 + 1
    EXPECT_EQ(text_segments(7, 16, 2, 12), 3);
    EXPECT_EQ(text_segments(7, 7.9, 2, 12), 2);    // 7 fragments
    EXPECT_EQ(text_segments(1, 0, 0.001, 0.001), 786);  // ceil(2 pi / 0.001) = 6284
    EXPECT_EQ(text_segments(-3, 100, 2, 12), 2);   // below GRID_FINE: 3 fragments
    EXPECT_EQ(text_segments(10, std::nan(""), 2, 12), 2);
    EXPECT_EQ(text_segments(10, 1e12, 2, 12), -1);  // beyond int
    EXPECT_EQ(text_segments(10, 0, 0, 0), -1);
}

TEST(Text2d, EmptyTextIsEmptyAsInOpenscad) {
    Polygon2d out;
    Status st = text_2d(params(""), out);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_TRUE(out.empty());
    Polygon2d spaces;
    st = text_2d(params("   "), spaces);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_TRUE(spaces.empty());  // DrawingCallback drops glyphs without outlines
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    test::write_file(dir.file("e.scad"), "linear_extrude(1) text(\"\");\n");
    std::string log;
    EXPECT_NE(test::run_command("openscad -o " + dir.file("e.stl") + " " + dir.file("e.scad"), &log), 0);
    EXPECT_NE(log.find("Current top level object is empty"), std::string::npos) << log;
}

TEST(Text2d, UnknownAlignWarnsInOpenscadsWordsAndActsAsDefault) {
    TextParams p = params("x", 5);
    Polygon2d base, odd;
    ASSERT_TRUE(text_2d(p, base).ok);
    p.halign = "middle", p.valign = "up";
    std::vector<std::string> warnings;
    ASSERT_TRUE(text_2d(p, odd, &warnings).ok);
    ASSERT_EQ(odd.outlines.size(), base.outlines.size());
    for (size_t i = 0; i < odd.outlines.size(); ++i) {
        ASSERT_EQ(odd.outlines[i].points.size(), base.outlines[i].points.size());
        for (size_t k = 0; k < odd.outlines[i].points.size(); ++k) {
            EXPECT_EQ(odd.outlines[i].points[k].x, base.outlines[i].points[k].x);
            EXPECT_EQ(odd.outlines[i].points[k].y, base.outlines[i].points[k].y);
        }
    }
    ASSERT_EQ(warnings.size(), 2u);
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    test::write_file(dir.file("w.scad"), scad_call(p));
    std::string log;
    EXPECT_EQ(test::run_command("openscad -o " + dir.file("w.svg") + " " + dir.file("w.scad"), &log), 0) << log;
    for (const std::string& w : warnings) EXPECT_NE(log.find(w), std::string::npos) << w << "\n" << log;
    // And a missing family warns nothing in 2021.01: fontconfig's best match is used silently.
    std::vector<std::string> none;
    TextParams missing = params("x", 5);
    missing.font = "NoSuchFont";
    ASSERT_TRUE(text_2d(missing, odd, &none).ok);
    EXPECT_TRUE(none.empty());
    test::write_file(dir.file("m.scad"), scad_call(missing));
    EXPECT_EQ(test::run_command("openscad -o " + dir.file("m.svg") + " " + dir.file("m.scad"), &log), 0) << log;
    EXPECT_EQ(log.find("WARNING"), std::string::npos) << log;
}

TEST(Text2d, ClosingPointIsNotRepeated) {
    Polygon2d out;
    ASSERT_TRUE(text_2d(params("O8", 10), out).ok);
    ASSERT_GE(out.outlines.size(), 5u);  // O: 2 loops, 8: 3
    for (const Outline2d& o : out.outlines) {
        ASSERT_GE(o.points.size(), 3u);
        EXPECT_FALSE(o.points.front().x == o.points.back().x && o.points.front().y == o.points.back().y);
    }
}

TEST(Text2d, BadInputIsAClearErrorNotACrash) {
    Polygon2d out;
    TextParams p = params("abc");
    p.size = std::nan("");
    Status st = text_2d(p, out);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("size"), std::string::npos) << st.message;
    p.size = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(text_2d(p, out).ok);
    p.size = 1e308;  // finite, but the points are not
    st = text_2d(p, out);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("overflow"), std::string::npos) << st.message;
    EXPECT_TRUE(out.empty());
    p.size = 1e300;  // huge but representable: openscad's points, scaled
    st = text_2d(p, out);
    EXPECT_TRUE(st.ok) << st.to_string();
    EXPECT_FALSE(out.empty());
    p.size = 10;
    p.spacing = std::nan("");
    EXPECT_FALSE(text_2d(p, out).ok);
    p.spacing = 1;
    p.fn = 1e12;
    st = text_2d(p, out);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("segments"), std::string::npos) << st.message;

    TextParams long_text = params(std::string(kTextMaxBytes + 1, 'W'));
    st = text_2d(long_text, out);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("limit"), std::string::npos) << st.message;
    // Within the byte limit but too many points for its $fn: refused while loading.
    TextParams many = params(std::string(200000, 'W'));
    many.fn = 1000;
    st = text_2d(many, out);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("points"), std::string::npos) << st.message;

    // Invalid UTF-8 and an embedded NUL: HarfBuzz's replacement glyphs, the text cut at the NUL.
    TextParams bytes = params(std::string("a\xff\xfe", 3) + std::string("\0zzz", 4));
    EXPECT_TRUE(text_2d(bytes, out).ok);
    Polygon2d cut;
    TextParams cut_params = params(std::string("a\xff\xfe", 3));
    ASSERT_TRUE(text_2d(cut_params, cut).ok);
    EXPECT_EQ(out.outlines.size(), cut.outlines.size());
}

TEST(Text2d, ThreadsGetTheSameOutlines) {
    const std::vector<std::string> fonts = {"", "DejaVu Serif", "DejaVu Sans Mono:style=Bold", "cmr10"};
    std::vector<Polygon2d> expected(fonts.size());
    for (size_t i = 0; i < fonts.size(); ++i) {
        TextParams p = params("Label 42", 3);
        p.font = fonts[i];
        ASSERT_TRUE(text_2d(p, expected[i]).ok);
    }
    std::vector<int> mismatches(8, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t) {
        threads.emplace_back([&, t] {
            for (int round = 0; round < 20; ++round) {
                const size_t i = size_t(t + round) % fonts.size();
                TextParams p = params("Label 42", 3);
                p.font = fonts[i];
                Polygon2d out;
                if (!text_2d(p, out).ok || out.outlines.size() != expected[i].outlines.size()) {
                    ++mismatches[t];
                    continue;
                }
                for (size_t k = 0; k < out.outlines.size(); ++k) {
                    const auto& a = out.outlines[k].points;
                    const auto& b = expected[i].outlines[k].points;
                    if (a.size() != b.size() ||
                        !std::equal(a.begin(), a.end(), b.begin(), [](Vec2 u, Vec2 v) { return u.x == v.x && u.y == v.y; }))
                        ++mismatches[t];
                }
            }
        });
    }
    for (auto& th : threads) th.join();
    for (int t = 0; t < 8; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

TEST(Text2d, FontFoldersAreOpenscadsOnThisMachine) {
    // FontCache adds the resource folder's fonts/ (next to the binary: ../share/openscad), then
    // $HOME/.fonts, then $OPENSCAD_FONT_PATH's folders, each only where it is a folder.
    namespace fs = std::filesystem;
    test::TempDir dir;
    const char* old_env = std::getenv("OPENSCAD_FONT_PATH");
    const std::string saved = old_env ? old_env : "";
    setenv("OPENSCAD_FONT_PATH", (dir.path() + ":/no/such/folder").c_str(), 1);
    const std::vector<std::string> folders = openscad_font_folders();
    if (old_env)
        setenv("OPENSCAD_FONT_PATH", saved.c_str(), 1);
    else
        unsetenv("OPENSCAD_FONT_PATH");
    std::vector<std::string> expected;
    std::string which;
    if (test::run_command("command -v openscad", &which) == 0) {
        while (!which.empty() && std::isspace(static_cast<unsigned char>(which.back()))) which.pop_back();
        std::error_code ec;
        const fs::path share = fs::canonical(which, ec).parent_path() / "../share/openscad";
        if (fs::is_directory(share / "color-schemes") && fs::is_directory(share / "fonts"))
            expected.push_back(fs::canonical(share / "fonts").generic_string());
    }
    if (const char* home = std::getenv("HOME"); home && fs::is_directory(std::string(home) + "/.fonts"))
        expected.push_back(std::string(home) + "/.fonts");
    expected.push_back(dir.path());
    EXPECT_EQ(folders, expected);
}

}  // namespace
