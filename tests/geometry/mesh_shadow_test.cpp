// mesh_shadow_loops must give the region OpenSCAD's projection() makes: the non-zero union of
// every face projected and turned counter-clockwise. The reference here builds that union from
// the faces themselves, as OpenSCAD does, through the same Clipper union.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/clipper_2d.h"
#include "geometry/hull_3d.h"
#include "geometry/mesh_shadow.h"

namespace csgray::geometry {
namespace {

Polygon2d faces_union(const TriangleMesh& mesh) {
    Polygon2d faces;
    for (const auto& t : mesh.triangles) {
        Outline2d o;
        for (int k = 0; k < 3; ++k) o.points.push_back({mesh.vertices[t[k]].x, mesh.vertices[t[k]].y});
        const double area = (o.points[1].x - o.points[0].x) * (o.points[2].y - o.points[0].y) -
                            (o.points[2].x - o.points[0].x) * (o.points[1].y - o.points[0].y);
        if (area == 0) continue;
        if (area < 0) std::swap(o.points[1], o.points[2]);
        faces.outlines.push_back(std::move(o));
    }
    // Each face counter-clockwise and no even-odd pass: OpenSCAD's projectionNoCut.
    faces.sanitized = true;
    return boolean_2d(BooleanOp::Union, {faces, Polygon2d{{}, true}});
}

Polygon2d loops_union(const TriangleMesh& mesh) {
    return boolean_2d(BooleanOp::Union, {Polygon2d{mesh_shadow_loops(mesh), true}, Polygon2d{{}, true}});
}

double area_of_difference(const Polygon2d& a, const Polygon2d& b) {
    return std::fabs(signed_area_2d(boolean_2d(BooleanOp::Difference, {a, b})));
}

// Several random convex blobs in one mesh, in random orientations, overlapping one another:
// the shape of a union that openscad would hand to projection() unevaluated.
TriangleMesh random_blobs(std::mt19937& rng, int blobs) {
    std::uniform_real_distribution<double> u(-1, 1);
    TriangleMesh all;
    for (int b = 0; b < blobs; ++b) {
        std::vector<Vec3> points;
        const Vec3 centre{3 * u(rng), 3 * u(rng), 3 * u(rng)};
        const Vec3 size{0.3 + std::fabs(u(rng)) * 2, 0.3 + std::fabs(u(rng)) * 2, 0.3 + std::fabs(u(rng)) * 2};
        for (int k = 0; k < 40; ++k) points.push_back({centre.x + size.x * u(rng), centre.y + size.y * u(rng), centre.z + size.z * u(rng)});
        TriangleMesh hull;
        EXPECT_TRUE(hull_3d(points, hull).ok);
        const uint32_t base = uint32_t(all.vertices.size());
        all.vertices.insert(all.vertices.end(), hull.vertices.begin(), hull.vertices.end());
        for (auto t : hull.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    return all;
}

TEST(MeshShadow, SameRegionAsTheUnionOfItsFaces) {
    std::mt19937 rng(20261217);
    for (int trial = 0; trial < 20; ++trial) {
        const TriangleMesh mesh = random_blobs(rng, 1 + trial % 5);
        const Polygon2d expected = faces_union(mesh), got = loops_union(mesh);
        const double area = signed_area_2d(expected);
        ASSERT_GT(area, 0);
        EXPECT_NEAR(signed_area_2d(got), area, 1e-9 * area) << "trial " << trial;
        EXPECT_LE(area_of_difference(expected, got) + area_of_difference(got, expected), 1e-9 * area) << "trial " << trial;
        // A closed mesh's faces cancel along every edge inside a patch: far fewer loops than faces.
        EXPECT_LT(mesh_shadow_loops(mesh).size(), mesh.triangles.size() / 4) << "trial " << trial;
    }
}

TEST(MeshShadow, OpenAndDuplicatedFacesStillMatch) {
    // A soup: random triangles with shared and unshared corners, some facing down, some twice.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int trial = 0; trial < 10; ++trial) {
        TriangleMesh soup;
        for (int k = 0; k < 30; ++k) soup.vertices.push_back({u(rng), u(rng), u(rng)});
        std::uniform_int_distribution<uint32_t> pick(0, 29);
        for (int k = 0; k < 40; ++k) soup.triangles.push_back({pick(rng), pick(rng), pick(rng)});
        soup.triangles.push_back(soup.triangles[0]);
        const Polygon2d expected = faces_union(soup), got = loops_union(soup);
        const double area = std::max(1e-12, signed_area_2d(expected));
        EXPECT_LE(area_of_difference(expected, got) + area_of_difference(got, expected), 1e-9 * area) << "trial " << trial;
    }
}

TEST(MeshShadow, EdgeOnFacesAndNothingLeaveNoLoops) {
    TriangleMesh wall;
    wall.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}};
    wall.triangles = {{0, 1, 2}};
    EXPECT_TRUE(mesh_shadow_loops(wall).empty());
    EXPECT_TRUE(mesh_shadow_loops(TriangleMesh{}).empty());
}

}  // namespace
}  // namespace csgray::geometry
