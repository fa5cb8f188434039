// geometry/: OpenSCAD 2021.01's fragment counts on values measured with the real openscad, every
// faceted and tessellated shape closed and outward, and the smooth tessellations within their
// chord error where it matters, on the facets between the vertices (fixed seeds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "exporters/number_text.h"
#include "geometry/openscad_facets.h"
#include "geometry/polyhedron.h"
#include "geometry/smooth_tessellation.h"
#include "geometry/unit_shapes.h"
#include "importers/openscad/csg_reader.h"

using namespace csgray;
using namespace csgray::geometry;

namespace {

// Fan triangles of polygon faces, as make_polyhedron triangulates them.
std::vector<std::array<uint32_t, 3>> fan(const PolyhedronFaces& faces) {
    std::vector<std::array<uint32_t, 3>> tris;
    for (size_t f = 0; f + 1 < faces.starts.size(); ++f)
        for (uint32_t k = faces.starts[f] + 1; k + 1 < faces.starts[f + 1]; ++k)
            tris.push_back({faces.indices[faces.starts[f]], faces.indices[k], faces.indices[k + 1]});
    return tris;
}

double volume(const std::vector<Vec3>& v, const std::vector<std::array<uint32_t, 3>>& tris) {
    double sum = 0;
    for (const auto& t : tris) sum += dot(v[t[0]], cross(v[t[1]], v[t[2]]));
    return sum / 6;
}

// Closed, every edge once each way, and enclosing a positive volume (so outward, not inward).
void expect_closed_outward(const std::vector<Vec3>& v, const std::vector<std::array<uint32_t, 3>>& tris,
                           double expected_volume, double tol) {
    EdgeReport e = check_edges(tris);
    EXPECT_EQ(e.boundary, 0u);
    EXPECT_EQ(e.nonmanifold, 0u);
    EXPECT_EQ(e.misoriented, 0u);
    EXPECT_NEAR(volume(v, tris), expected_volume, tol * expected_volume);
}

void expect_closed_outward(const TriangleMesh& m, double expected_volume, double tol) {
    expect_closed_outward(m.vertices, m.triangles, expected_volume, tol);
}

// The largest distance to the true surface over `per` random points on every facet (and its
// corners), by a distance function of the surface.
template <class Distance>
double max_facet_error(const TriangleMesh& m, Distance distance, std::mt19937& rng, int per) {
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0;
    for (const auto& t : m.triangles) {
        const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
        worst = std::max({worst, distance(a), distance((a + b + c) / 3)});
        for (int k = 0; k < per; ++k) {
            double s = u(rng), r = u(rng);
            if (s + r > 1) s = 1 - s, r = 1 - r;
            worst = std::max(worst, distance(a + (b - a) * s + (c - a) * r));
        }
    }
    return worst;
}

// Distance from (x, y) to the segment p-q in a plane.
double segment_distance(double x, double y, double px, double py, double qx, double qy) {
    const double dx = qx - px, dy = qy - py;
    double t = ((x - px) * dx + (y - py) * dy) / (dx * dx + dy * dy);
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(x - px - t * dx, y - py - t * dy);
}

}  // namespace

// Measured with openscad 2021.01: `cylinder(r = R, h = 1, $fn = N, $fa = A, $fs = S)` exported to
// STL has 2 x fragments distinct vertices.
TEST(GeometryFragments, MatchOpenscadsExports) {
    struct Case {
        double r, fn, fa, fs;
        int fragments;
    };
    const Case cases[] = {
        {10, 0, 12, 2, 30},   {1, 0, 12, 2, 5},    {5, 0, 12, 2, 16},  {0.5, 0, 12, 2, 5},
        {3, 0, 5, 0.1, 72},   {2, 0, 30, 0.5, 12}, {1, 8, 12, 2, 8},   {1, 7.9, 12, 2, 7},
        {1, 2.5, 12, 2, 3},   {100, 0, 12, 2, 30}, {0.01, 0, 0.001, 0.001, 7}, {4, 0, 1, 1, 26},
    };
    for (const Case& c : cases)
        EXPECT_EQ(openscad_fragments(c.r, c.fn, c.fs, c.fa), c.fragments) << c.r << " " << c.fn << " " << c.fa << " " << c.fs;
    EXPECT_EQ(openscad_fragments(1e-7, 30, 2, 12), 3);  // below GRID_FINE
    EXPECT_EQ(openscad_fragments(1, INFINITY, 2, 12), 3);
}

// Also measured: sphere(r = 10) has 450 distinct vertices (30 x 15 rings), sphere(r = 1) 15
// (5 x 3), sphere(r = 3, $fn = 7) 28 (7 x 4); rotate_extrude() translate([3, 0]) circle(r = 1)
// 65 (13 sweeps of 5), and with $fs = 0.5 translate([2, 0]) circle(r = 0.5) 210 (30 of 7).
TEST(GeometryFragments, SphereAndTorusCountsMatchOpenscad) {
    auto sphere_points = [](double r, double fn) { return openscad_sphere(r, openscad_fragments(r, fn, 2, 12)).points.size(); };
    EXPECT_EQ(sphere_points(10, 0), 450u);
    EXPECT_EQ(sphere_points(1, 0), 15u);
    EXPECT_EQ(sphere_points(3, 7), 28u);
    TorusFragments t = openscad_torus_fragments(3, 1, 0, 2, 12);
    EXPECT_EQ(t.sweep, 13);
    EXPECT_EQ(t.circle, 5);
    t = openscad_torus_fragments(2, 0.5, 0, 0.5, 12);
    EXPECT_EQ(t.sweep * t.circle, 210);
    EXPECT_EQ(openscad_unit_torus(t, 0.25).vertices.size(), 210u);
}

// The formula's shape on random inputs: $fn > 0 truncates (at least 3); otherwise at least 5,
// never more than 360 / $fa rounded up, and growing with r.
TEST(GeometryFragments, FollowTheFormulaOnRandomInputs) {
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> lr(-3, 3), fa(0.5, 60), fs(0.05, 5), fn(0.01, 100);
    for (int i = 0; i < 2000; ++i) {
        const double r = std::pow(10.0, lr(rng)), a = fa(rng), s = fs(rng), n = fn(rng);
        EXPECT_EQ(openscad_fragments(r, n, s, a), std::max(3, int(n))) << "fn " << n;
        const int f = openscad_fragments(r, 0, s, a);
        EXPECT_GE(f, 5);
        EXPECT_LE(f, std::max(5, int(std::ceil(360 / a))));
        EXPECT_LE(f, openscad_fragments(r * 1.5, 0, s, a));
    }
}

TEST(GeometryOpenscadFacets, SpheresAndCylindersAreClosedConvexAndOutward) {
    std::mt19937 rng(2021);
    std::uniform_int_distribution<int> fragments(3, 48);
    std::uniform_real_distribution<double> radius(0.05, 20);
    for (int i = 0; i < 60; ++i) {
        const int n = fragments(rng);
        const double r = radius(rng), r2 = i % 3 == 0 ? 0 : radius(rng), r1 = i % 3 == 1 ? 0 : radius(rng);
        Facets sphere = openscad_sphere(r, n);
        ASSERT_EQ(sphere.points.size(), size_t(n) * size_t(openscad_sphere_rings(n)));
        // Inscribed: a facet's volume is below the ball's and, for many fragments, close to it.
        double v = volume(sphere.points, fan(sphere.faces)), ball = 4 * M_PI / 3 * r * r * r;
        EXPECT_GT(v, 0);
        EXPECT_LT(v, ball);
        expect_closed_outward(sphere.points, fan(sphere.faces), v, 1e-12);
        EXPECT_EQ(make_polyhedron(sphere.points, sphere.faces).kind, PolyhedronShape::Kind::Convex) << n << " " << r;

        Facets cyl = openscad_cylinder(r1, r2, -1, 2, n);
        // The prismatoid's volume: h (A1 + A2 + sqrt(A1 A2)) / 3 with A = n/2 r^2 sin(2 pi / n).
        const double k = 0.5 * n * std::sin(2 * M_PI / n), a1 = k * r1 * r1, a2 = k * r2 * r2;
        expect_closed_outward(cyl.points, fan(cyl.faces), 3 * (a1 + a2 + std::sqrt(a1 * a2)) / 3, 1e-9);
        EXPECT_EQ(make_polyhedron(cyl.points, cyl.faces).kind, PolyhedronShape::Kind::Convex) << n << " " << r1 << " " << r2;
    }
}

TEST(GeometryOpenscadFacets, TorusIsClosedAndOutward) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> fragments(3, 40);
    std::uniform_real_distribution<double> minor(0.05, 0.95);
    for (int i = 0; i < 30; ++i) {
        TorusFragments f{fragments(rng), fragments(rng)};
        const double m = minor(rng);
        TriangleMesh t = openscad_unit_torus(f, m);
        EdgeReport e = check_edges(t.triangles);
        EXPECT_TRUE(e.closed());
        EXPECT_EQ(e.misoriented, 0u);
        EXPECT_GT(volume(t.vertices, t.triangles), 0);
        EXPECT_LT(volume(t.vertices, t.triangles), 2 * M_PI * M_PI * m * m);
        // OpenSCAD's full turn starts at 180 degrees: the first ring's outer point is at -x.
        EXPECT_NEAR(t.vertices[0].x, -(1 + m), 1e-12);
        EXPECT_NEAR(t.vertices[0].y, 0, 1e-12);
    }
}

TEST(GeometryUnitShapes, BoxIsTheUnitCubeOutward) {
    const std::array<Vec3, 8> corners = unit_box_corners();
    for (const auto& q : kUnitBoxQuads) {
        // Planar and facing away from the centre.
        const Vec3 n = cross(corners[q[1]] - corners[q[0]], corners[q[2]] - corners[q[0]]);
        EXPECT_NEAR(dot(n, corners[q[3]] - corners[q[0]]), 0, 1e-15);
        EXPECT_GT(dot(n, corners[q[0]] - Vec3{0.5, 0.5, 0.5}), 0);
    }
    TriangleMesh box = unit_box_mesh();
    EXPECT_EQ(box.triangles.size(), 12u);
    expect_closed_outward(box, 1, 1e-15);
}

TEST(GeometryUnitShapes, ConesAreClosedOutwardFrusta) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> radius(0, 1);
    std::uniform_int_distribution<int> sides(3, 64);
    for (int i = 0; i < 50; ++i) {
        const double r0 = i % 4 == 0 ? 0 : radius(rng), r1 = i % 4 == 1 ? 0 : radius(rng);
        const int n = sides(rng);
        const double k = 0.5 * n * std::sin(2 * M_PI / n), a0 = k * r0 * r0, a1 = k * r1 * r1;
        expect_closed_outward(unit_cone(r0, r1, n), (a0 + a1 + std::sqrt(a0 * a1)) / 3, 1e-9);
    }
}

TEST(GeometrySmooth, SphereStaysWithinTheChordError) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> le(-2.7, -0.7);
    for (int i = 0; i < 6; ++i) {
        const double e = std::pow(10.0, le(rng));
        TriangleMesh m = smooth_unit_sphere(e);
        expect_closed_outward(m, 4 * M_PI / 3, 3 * e);  // inscribed: short by about 3 mean sags
        const double err = max_facet_error(m, [](Vec3 p) { return std::fabs(1 - length(p)); }, rng, 4);
        EXPECT_LE(err, e) << "e " << e;
        // Not wastefully fine either: within an order of magnitude of the budget.
        EXPECT_GT(err, e / 10) << "e " << e;
    }
}

TEST(GeometrySmooth, ConeStaysWithinTheChordError) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> le(-3, -1), radius(0, 1);
    for (int i = 0; i < 12; ++i) {
        const double e = std::pow(10.0, le(rng)), r0 = i % 3 == 0 ? 0 : radius(rng), r1 = i % 3 == 1 ? 1 : radius(rng);
        TriangleMesh m = smooth_unit_cone(r0, r1, e);
        EXPECT_TRUE(check_edges(m.triangles).closed());
        // The profile in the (rho, z) half-plane: bottom cap, side, top cap.
        auto distance = [&](Vec3 p) {
            const double rho = std::hypot(p.x, p.y);
            return std::min({segment_distance(rho, p.z, 0, 0, r0, 0), segment_distance(rho, p.z, r0, 0, r1, 1),
                             segment_distance(rho, p.z, r1, 1, 0, 1)});
        };
        EXPECT_LE(max_facet_error(m, distance, rng, 8), e) << "e " << e << " r0 " << r0 << " r1 " << r1;
    }
}

TEST(GeometrySmooth, TorusStaysWithinTheChordError) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> le(-2.5, -1), minor(0.05, 0.95);
    for (int i = 0; i < 8; ++i) {
        const double e = std::pow(10.0, le(rng)), m = minor(rng);
        TriangleMesh t = smooth_unit_torus(m, e);
        EdgeReport edges = check_edges(t.triangles);
        EXPECT_TRUE(edges.closed());
        EXPECT_EQ(edges.misoriented, 0u);
        EXPECT_GT(volume(t.vertices, t.triangles), 0);
        auto distance = [&](Vec3 p) { return std::fabs(std::hypot(std::hypot(p.x, p.y) - 1, p.z) - m); };
        EXPECT_LE(max_facet_error(t, distance, rng, 4), e) << "e " << e << " minor " << m;
    }
    // A horn torus is pulled in, so its mesh stays manifold.
    TriangleMesh horn = smooth_unit_torus(1, 1e-2);
    EXPECT_EQ(check_edges(horn.triangles).misoriented, 0u);
    EXPECT_TRUE(check_edges(horn.triangles).closed());
}

TEST(GeometrySmooth, ChordSegmentsBoundTheSag) {
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> lr(-2, 2), le(-5, -1);
    for (int i = 0; i < 1000; ++i) {
        const double r = std::pow(10.0, lr(rng)), e = std::pow(10.0, le(rng)) * r;
        const int n = chord_segments(r, e, 3);
        EXPECT_LE(r * (1 - std::cos(M_PI / n)), e * (1 + 1e-9));
        if (n > 3 && n < 100000) {
            EXPECT_GT(r * (1 - std::cos(M_PI / (n - 1))), e * (1 - 1e-9));  // the fewest that do
        }
    }
    EXPECT_EQ(chord_segments(0.5, 1, 6), 6);
}

// The .csg importer's --fidelity faceted reads a sphere() or cylinder() into exactly the
// polyhedron a direct call makes (make_polyhedron of openscad_sphere / openscad_cylinder), which
// is the call ground_truth's facet_tree makes instead of printing and re-parsing the statement:
// same half-spaces and vertices, bit for bit, on random radii and special variables.
TEST(GeometryConsumers, ImporterFacetsAsADirectCall) {
    std::mt19937 rng(1501);
    std::uniform_real_distribution<double> lr(-1.5, 1.5), fa(1, 40), fs(0.05, 3), unit(0, 1);
    auto text = [](double v) {
        std::string s;
        exporters::append_number(s, v);  // as the .csg writer prints numbers: they read back exact
        return s;
    };
    for (int i = 0; i < 40; ++i) {
        const double fn = i % 4 == 0 ? double(3 + i) : 0, a = fa(rng), s = fs(rng), r = std::pow(10.0, lr(rng));
        std::string statement;
        Facets direct;
        if (i % 2 == 0) {
            statement = "sphere(r = " + text(r);
            direct = openscad_sphere(r, openscad_fragments(r, fn, s, a));
        } else {
            const double r1 = i % 3 == 0 ? 0 : unit(rng) * r;
            statement = "cylinder(h = 1, r1 = " + text(r1) + ", r2 = " + text(r) + ", center = true";
            direct = openscad_cylinder(r1, r, -0.5, 0.5, openscad_fragments(r, fn, s, a));
        }
        statement += ", $fn = " + text(fn) + ", $fa = " + text(a) + ", $fs = " + text(s) + ");";
        Tree parsed;
        openscad::CsgReadOptions read;
        read.fidelity = openscad::Fidelity::Faceted;
        ASSERT_TRUE(openscad::parse_csg(statement, "consumers.csg", parsed, nullptr, read).ok) << statement;
        ASSERT_EQ(parsed.polyhedra.size(), 1u) << statement;
        PolyhedronShape shape = make_polyhedron(direct.points, direct.faces);
        ASSERT_EQ(shape.kind, PolyhedronShape::Kind::Convex) << statement;
        const ConvexPolyhedron &x = shape.convex, &y = parsed.polyhedra[0];
        ASSERT_EQ(x.vertices.size(), y.vertices.size()) << statement;
        ASSERT_EQ(x.planes.size(), y.planes.size()) << statement;
        for (size_t k = 0; k < x.vertices.size(); ++k) {
            EXPECT_EQ(x.vertices[k].x, y.vertices[k].x) << statement;
            EXPECT_EQ(x.vertices[k].y, y.vertices[k].y);
            EXPECT_EQ(x.vertices[k].z, y.vertices[k].z);
        }
        for (size_t k = 0; k < x.planes.size(); ++k) {
            EXPECT_EQ(x.planes[k].offset, y.planes[k].offset) << statement;
            EXPECT_EQ(x.planes[k].normal.x, y.planes[k].normal.x);
            EXPECT_EQ(x.planes[k].normal.y, y.planes[k].normal.y);
            EXPECT_EQ(x.planes[k].normal.z, y.planes[k].normal.z);
        }
    }
}
