// A convex polyhedron of many planes is traced through the triangle mesh of its faces (its own,
// or rebuilt from its planes where it has none). The
// expected hits come from clipping the ray against the polyhedron's own half-spaces in double
// (independent of the mesh, its BVH and the kernel), on random hulls under random affine maps.
#include <gtest/gtest.h>

#include <random>

#include "core/convex_faces.h"
#include "core/flatten.h"
#include "cpu_reference/embree_renderer.h"
#include "geometry/hull_3d.h"
#include "geometry/polyhedron.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// The convex polyhedron (half-spaces) of the hull of `count` random points on the unit sphere.
ConvexPolyhedron random_hull(uint64_t seed, int count) {
    std::mt19937_64 rng(seed);
    std::vector<Vec3> points;
    for (int i = 0; i < count; ++i) points.push_back(test::random_unit(rng));
    TriangleMesh hull;
    EXPECT_TRUE(geometry::hull_3d(points, hull).ok);
    geometry::PolyhedronFaces faces;
    for (const auto& tri : hull.triangles) {
        faces.starts.push_back(uint32_t(faces.indices.size()));
        faces.indices.insert(faces.indices.end(), tri.begin(), tri.end());
    }
    faces.starts.push_back(uint32_t(faces.indices.size()));
    geometry::PolyhedronShape shape = geometry::make_polyhedron(hull.vertices, faces);
    EXPECT_EQ(shape.kind, geometry::PolyhedronShape::Kind::Convex);
    return shape.convex;
}

// First crossing after tmin of the ray with the solid {x : n.x <= offset for every plane}.
double clip_against_planes(const ConvexPolyhedron& poly, const Affine& to_world, const Ray& ray) {
    const Affine to_local = inverse(to_world);
    const Vec3 o = to_local.point(ray.origin), d = to_local.vector(ray.direction);
    double enter = -kInfinity, leave = kInfinity;
    for (const Plane& pl : poly.planes) {
        const double denom = dot(pl.normal, d), room = pl.offset - dot(pl.normal, o);
        if (denom == 0) {
            if (room < 0) return kInfinity;
            continue;
        }
        const double t = room / denom;
        if (denom < 0) enter = std::max(enter, t);
        else leave = std::min(leave, t);
    }
    if (enter > leave) return kInfinity;
    if (enter > ray.tmin) return enter;
    return leave > ray.tmin ? leave : kInfinity;
}

Affine random_placement(std::mt19937_64& rng) {
    Affine a = test::random_axis_rotation(rng) * Affine::scaling({test::uniform(rng, 0.2, 5), test::uniform(rng, 0.2, 5),
                                                                   test::uniform(rng, 0.2, 5)});
    return Affine::translation({test::uniform(rng, -10, 10), test::uniform(rng, -10, 10), test::uniform(rng, -10, 10)}) * a;
}

TEST(ConvexPolyhedronMesh, ManyPlanedPolyhedraTraceAsTheirHalfSpaces) {
    uint64_t rays_total = 0, disagreements = 0;
    for (uint64_t seed = 1; seed <= 12; ++seed) {
        std::mt19937_64 rng(seed * 31);
        Tree tree;
        tree.polyhedra.push_back(random_hull(seed, 100 + int(seed) * 30));
        // Odd seeds: faces rebuilt from the planes, as for a polyhedron read from .csgb or JSON.
        if (seed % 2) tree.polyhedra[0].triangles.clear();
        ASSERT_GT(tree.polyhedra[0].planes.size(), 192u);
        Primitive p;
        p.kind = PrimitiveKind::ConvexPolyhedron;
        p.shape = 0;
        p.transform = random_placement(rng);
        tree.root = tree.add_leaf(p);
        FlatScene scene = flatten(tree);
        ASSERT_EQ(scene.primitives[0].info.x, uint32_t(PrimitiveKind::Mesh)) << "seed " << seed;
        EXPECT_TRUE(scene.planes.empty());
        std::vector<Ray> rays = test::random_rays(seed, scene.bounds, 2000);
        EmbreeRenderer cpu(scene);
        const std::vector<RayHit> by_cpu = test::trace_with(cpu, rays), by_kernel = test::trace_kernel(scene, rays);
        const double scale = scene.bounds.diagonal();
        for (size_t i = 0; i < rays.size(); ++i) {
            const double expected = clip_against_planes(tree.polyhedra[0], p.transform, rays[i]);
            for (const RayHit* got : {&by_cpu[i], &by_kernel[i]}) {
                ++rays_total;
                const bool agree = std::isinf(expected) ? !got->hit()
                                                        : got->hit() && std::fabs(got->t - expected) * length(rays[i].direction) <= 1e-5 * scale;
                if (!agree) {
                    ++disagreements;
                    if (disagreements <= 5) ADD_FAILURE() << "seed " << seed << ": expected t " << expected << ", got " << got->t;
                }
            }
        }
    }
    EXPECT_EQ(disagreements, 0u) << "of " << rays_total;
}

TEST(ConvexPolyhedronMesh, TheMeshIsClosedWithThePolyhedronsVolume) {
    for (uint64_t seed = 1; seed <= 10; ++seed) {
        ConvexPolyhedron poly = random_hull(seed + 100, 20 + int(seed) * 17);
        if (seed % 2) poly.triangles.clear();
        std::optional<TriangleMesh> mesh = convex_polyhedron_mesh(poly);
        ASSERT_TRUE(mesh) << "seed " << seed;
        EXPECT_TRUE(geometry::check_edges(mesh->triangles).closed());
        EXPECT_EQ(geometry::check_edges(mesh->triangles).misoriented, 0u);
        // Volume by the divergence theorem against the volume of the same hull cut into tetrahedra
        // from an interior point over the planes' distances: both must be the solid's volume.
        double from_mesh = 0;
        for (const auto& t : mesh->triangles)
            from_mesh += dot(mesh->vertices[t[0]], cross(mesh->vertices[t[1]], mesh->vertices[t[2]])) / 6;
        Vec3 centre;
        for (const Vec3& v : poly.vertices) centre = centre + v;
        centre = centre / double(poly.vertices.size());
        double from_planes = 0;
        for (const auto& t : mesh->triangles) {
            const Vec3 a = mesh->vertices[t[0]], b = mesh->vertices[t[1]], c = mesh->vertices[t[2]];
            const Vec3 n = normalize(cross(b - a, c - a));
            double height = kInfinity;
            for (const Plane& pl : poly.planes)
                if (dot(pl.normal, n) > 1 - 1e-9) height = pl.offset - dot(pl.normal, centre);
            ASSERT_FALSE(std::isinf(height)) << "a triangle on no plane, seed " << seed;
            from_planes += height * length(cross(b - a, c - a)) / 6;
        }
        EXPECT_GT(from_mesh, 0);
        EXPECT_NEAR(from_mesh, from_planes, 1e-9 * from_planes) << "seed " << seed;
    }
}

TEST(ConvexPolyhedronMesh, VerticesThatDoNotMatchThePlanesKeepTheHalfSpaces) {
    ConvexPolyhedron poly = random_hull(7, 200);
    poly.triangles.clear();
    poly.vertices.erase(poly.vertices.begin() + 3);  // a corner lost: faces around it no longer close
    EXPECT_FALSE(convex_polyhedron_mesh(poly));
    Tree tree;
    tree.polyhedra.push_back(poly);
    Primitive p;
    p.kind = PrimitiveKind::ConvexPolyhedron;
    p.shape = 0;
    tree.root = tree.add_leaf(p);
    FlatScene scene = flatten(tree);
    EXPECT_EQ(scene.primitives[0].info.x, uint32_t(PrimitiveKind::ConvexPolyhedron));
    EXPECT_EQ(scene.planes.size(), poly.planes.size());
}

TEST(ConvexPolyhedronMesh, FewPlanesStayHalfSpaces) {
    ConvexPolyhedron poly = random_hull(3, 12);
    ASSERT_LE(poly.planes.size(), 192u);
    Tree tree;
    tree.polyhedra.push_back(poly);
    Primitive p;
    p.kind = PrimitiveKind::ConvexPolyhedron;
    p.shape = 0;
    tree.root = tree.add_leaf(p);
    FlatScene scene = flatten(tree);
    EXPECT_EQ(scene.primitives[0].info.x, uint32_t(PrimitiveKind::ConvexPolyhedron));
    EXPECT_TRUE(scene.triangles.empty());
}

}  // namespace
}  // namespace csgray
