// Faces of a polyhedron() that are not planar, or not convex, triangulated as OpenSCAD 2021.01
// does (geometry/face_triangulation.h): against the diagonals of openscad's own STL export, and
// against the area of the polygon (a triangulation covers the face exactly once).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/face_triangulation.h"
#include "geometry/polyhedron.h"
#include "openscad_oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::geometry;

namespace {

// A closed tube of `around` x `along` side quads whose corners are pushed in and out at random, so
// the quads are not planar: some nearly rectangular (within libtess2's 0.01 angle slack), some
// far from it. Caps are flat `around`-gons. OpenSCAD's faces are clockwise seen from outside.
struct Tube {
    std::vector<Vec3> points;
    std::vector<std::vector<uint32_t>> faces;
};

Tube noisy_tube(uint64_t seed, int around, int along, double noise) {
    std::mt19937_64 rng(seed);
    Tube t;
    for (int j = 0; j <= along; ++j)
        for (int i = 0; i < around; ++i) {
            const double a = 2 * M_PI * i / around;
            const double r = 10 + test::uniform(rng, -noise, noise);
            // Rings at exact z, so quads on faces whose long axis is y are tied in s (libtess2's
            // first key): the second key's sign (CheckOrientation) decides their diagonal.
            t.points.push_back({r * std::cos(a), r * std::sin(a), 3.0 * j});
        }
    auto at = [&](int i, int j) { return uint32_t(j * around + (i % around)); };
    for (int j = 0; j < along; ++j)
        for (int i = 0; i < around; ++i) t.faces.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    std::vector<uint32_t> bottom, top;
    for (int i = 0; i < around; ++i) bottom.push_back(at(i, 0)), top.push_back(at(around - 1 - i, along));
    t.faces.push_back(bottom);
    t.faces.push_back(top);
    return t;
}

std::string scad_text(const Tube& t) {
    std::ostringstream s;
    s.precision(17);
    s << "polyhedron(points = [";
    for (size_t k = 0; k < t.points.size(); ++k)
        s << (k ? ", " : "") << "[" << t.points[k].x << ", " << t.points[k].y << ", " << t.points[k].z << "]";
    s << "], faces = [";
    for (size_t f = 0; f < t.faces.size(); ++f) {
        s << (f ? ", " : "") << "[";
        for (size_t k = 0; k < t.faces[f].size(); ++k) s << (k ? ", " : "") << t.faces[f][k];
        s << "]";
    }
    s << "]);";
    return s.str();
}

PolyhedronShape make(const Tube& t) {
    PolyhedronFaces pf;
    pf.starts.push_back(0);
    for (const auto& f : t.faces) {
        pf.indices.insert(pf.indices.end(), f.begin(), f.end());
        pf.starts.push_back(uint32_t(pf.indices.size()));
    }
    return make_polyhedron(t.points, pf);
}

// Each side triangle (one not in a cap plane) as its sorted corners, by index into `points`:
// a mesh vertex is matched to the nearest point (the STL holds them as floats).
std::set<std::array<uint32_t, 3>> side_triangles(const TriangleMesh& m, const std::vector<Vec3>& points, double top_z) {
    std::set<std::array<uint32_t, 3>> out;
    auto nearest = [&](const Vec3& v) {
        uint32_t best = 0;
        for (uint32_t k = 1; k < points.size(); ++k)
            if (length(points[k] - v) < length(points[best] - v)) best = k;
        EXPECT_LT(length(points[best] - v), 1e-4);
        return best;
    };
    for (const auto& t : m.triangles) {
        std::array<uint32_t, 3> c{nearest(m.vertices[t[0]]), nearest(m.vertices[t[1]]), nearest(m.vertices[t[2]])};
        const double z0 = points[c[0]].z, z1 = points[c[1]].z, z2 = points[c[2]].z;
        if (z0 == z1 && z1 == z2 && (z0 == 0 || z0 == top_z)) continue;
        std::sort(c.begin(), c.end());
        out.insert(c);
    }
    return out;
}

double triangle_area_2d(Vec3 a, Vec3 b, Vec3 c) { return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)); }

TEST(FaceTriangulation, NonPlanarQuadsGetOpenscadsDiagonals) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    for (uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        // Small noise: most quads are nearly cocircular in projection, inside libtess2's slack.
        const double noise = seed <= 2 ? 0.02 * double(seed) : 0.6;
        const Tube tube = noisy_tube(seed, 24, 6, noise);
        const PolyhedronShape shape = make(tube);
        ASSERT_EQ(shape.kind, PolyhedronShape::Kind::Mesh) << seed;
        const TriangleMesh theirs = test::scad::openscad_mesh(dir, scad_text(tube), "tube" + std::to_string(seed));
        const auto a = side_triangles(shape.mesh, tube.points, 18.0);
        const auto b = side_triangles(theirs, tube.points, 18.0);
        EXPECT_EQ(a.size(), size_t(24 * 6 * 2)) << seed;
        size_t differ = 0;
        for (const auto& t : a) differ += !b.count(t);
        EXPECT_EQ(differ, 0u) << "seed " << seed << ": " << differ << " of " << a.size() << " side triangles are not openscad's";
    }
}

TEST(FaceTriangulation, NonConvexFaceIsCoveredOnce) {
    // A star-shaped planar face (every other corner pulled in, 10 % jitter): a fan from corner 0
    // would cover points outside it. The triangles' signed areas must add up to the polygon's, each positive.
    // Past 64 corners GLU's sweep fills the face; 5,000 would keep ear clipping (cubic at worst) busy far longer.
    std::mt19937_64 rng(7);
    std::vector<int> sizes;
    for (int n = 5; n < 25; ++n) sizes.push_back(n);
    for (int n : {64, 65, 300, 5000}) sizes.push_back(n);
    for (int n : sizes) {
        std::vector<Vec3> pts;
        for (int k = 0; k < n; ++k) {
            const double a = 2 * M_PI * k / n;
            const double r = (k % 2 ? 3 : 10) * test::uniform(rng, 0.9, 1.1);
            pts.push_back({r * std::cos(a), r * std::sin(a), 0});
        }
        std::vector<uint32_t> corners(n);
        for (int k = 0; k < n; ++k) corners[k] = uint32_t(k);
        std::vector<std::array<uint32_t, 3>> tris;
        triangulate_face_openscad(pts, corners.data(), corners.size(), tris);
        ASSERT_EQ(tris.size(), size_t(n - 2)) << n;
        double polygon = 0, sum = 0;
        for (int k = 0; k < n; ++k) polygon += triangle_area_2d({}, pts[k], pts[(k + 1) % n]);
        for (const auto& t : tris) {
            const double a = triangle_area_2d(pts[t[0]], pts[t[1]], pts[t[2]]);
            EXPECT_GT(a, 0) << n;
            sum += a;
        }
        EXPECT_NEAR(sum, polygon, 1e-9 * polygon) << n;
    }
}

}  // namespace
