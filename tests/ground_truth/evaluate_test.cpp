// CGAL's evaluation of trees into meshes: exact volumes for flat solids, the stated chord error
// for curved ones, leaf ids on every face, the on-disk cache, and clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ground_truth/ground_truth.h"
#include "ground_truth_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

ground_truth::EvaluateOptions no_cache() {
    ground_truth::EvaluateOptions o;
    o.use_cache = false;
    return o;
}

TEST(GroundTruth, BoxBooleansHaveExactVolumesAndLeafIds) {
    Primitive a = test::make_leaf(PrimitiveKind::Box, {}, 0);
    Primitive b = test::make_leaf(PrimitiveKind::Box, Affine::translation({0.5, 0.25, 0}), 1);
    const struct {
        NodeKind op;
        double volume;
    } cases[] = {{NodeKind::Union, 1.625}, {NodeKind::Intersection, 0.375}, {NodeKind::Difference, 0.625}};
    for (const auto& c : cases) {
        ground_truth::EvaluatedMesh m;
        ASSERT_TRUE(ground_truth::evaluate(test::two_leaves(c.op, a, b), no_cache(), m).ok);
        EXPECT_NEAR(m.volume, c.volume, 1e-12) << to_string(c.op);
        EXPECT_NEAR(test::mesh_volume(m.mesh), c.volume, 1e-12) << to_string(c.op);
        EXPECT_TRUE(test::closed_and_oriented(m.mesh)) << to_string(c.op);
        ASSERT_EQ(m.face_leaf.size(), m.mesh.triangles.size());
        // Faces of each box lie on that box's planes, and both boxes show in each result.
        bool seen[2] = {false, false};
        for (size_t f = 0; f < m.face_leaf.size(); ++f) {
            int32_t id = m.face_leaf[f];
            ASSERT_TRUE(id == 0 || id == 1);
            seen[id] = true;
            double lo = id == 0 ? 0 : 0.5, lo_y = id == 0 ? 0 : 0.25;
            for (uint32_t v : m.mesh.triangles[f]) {
                Vec3 p = m.mesh.vertices[v];
                bool on = std::fabs(p.x - lo) < 1e-12 || std::fabs(p.x - lo - 1) < 1e-12 || std::fabs(p.y - lo_y) < 1e-12 ||
                          std::fabs(p.y - lo_y - 1) < 1e-12 || std::fabs(p.z) < 1e-12 || std::fabs(p.z - 1) < 1e-12;
                EXPECT_TRUE(on) << "face " << f << " of leaf " << id << " is off its box";
            }
        }
        EXPECT_TRUE(seen[0] && seen[1]) << to_string(c.op);
    }
}

// |V_mesh - V| <= e * area: every point of the surface is within e of the mesh.
TEST(GroundTruth, CurvedLeavesMeetTheChordError) {
    const double e = 1e-3, r = 2;
    Affine rot;  // a rotation about z by 30 degrees and a uniform scale r
    rot.m = {{{r * std::cos(0.5), -r * std::sin(0.5), 0, 0.3}, {r * std::sin(0.5), r * std::cos(0.5), 0, -1}, {0, 0, r, 2}}};
    struct Case {
        Primitive p;
        double volume, area;
    };
    std::vector<Case> cases;
    cases.push_back({test::make_leaf(PrimitiveKind::Sphere, rot, 0), 4.0 / 3 * M_PI * r * r * r, 4 * M_PI * r * r});
    Primitive cone = test::make_leaf(PrimitiveKind::Cone, rot, 0);
    cone.cone_r0 = 1, cone.cone_r1 = 0.5;  // frustum radii r and r/2, height r
    double slant = std::sqrt(r * r + 0.25 * r * r);
    cases.push_back({cone, M_PI * r / 3 * (r * r + r * r / 2 + r * r / 4),
                      M_PI * (r * r + r * r / 4) + M_PI * (r + r / 2) * slant});
    Primitive torus = test::make_leaf(PrimitiveKind::Torus, rot, 0);
    torus.torus_minor = 0.3;
    cases.push_back({torus, 2 * M_PI * M_PI * r * (0.3 * r) * (0.3 * r), 4 * M_PI * M_PI * r * 0.3 * r});
    for (const Case& c : cases) {
        Tree t;
        t.root = t.add_leaf(c.p);
        ground_truth::EvaluateOptions o = no_cache();
        o.chord_error = e;
        ground_truth::EvaluatedMesh m;
        ASSERT_TRUE(ground_truth::evaluate(t, o, m).ok) << to_string(c.p.kind);
        EXPECT_TRUE(test::closed_and_oriented(m.mesh)) << to_string(c.p.kind);
        EXPECT_LE(std::fabs(m.volume - c.volume), e * c.area) << to_string(c.p.kind);
        // And not far finer than asked: a tenth of the error bound would mean too many triangles.
        EXPECT_GE(std::fabs(m.volume - c.volume), 0.05 * e * c.area) << to_string(c.p.kind);
        EXPECT_EQ(m.chord_error, e);
    }
}

// Without an explicit chord error the default is 1e-3 of the model's bounding-box diagonal.
TEST(GroundTruth, DefaultChordErrorIsAThousandthOfTheDiagonal) {
    Tree t;
    t.root = t.add_leaf(test::make_leaf(PrimitiveKind::Sphere, Affine::scaling({3, 3, 3}), 0));
    ground_truth::EvaluatedMesh m;
    ASSERT_TRUE(ground_truth::evaluate(t, no_cache(), m).ok);
    EXPECT_NEAR(m.chord_error, 1e-3 * std::sqrt(3.0) * 6, 1e-15);
}

// openscad's own export of `scad` as OFF: its corners and its volume.
void openscad_off(const std::string& scad, std::vector<Vec3>& corners, double& volume) {
    test::TempDir dir;
    std::ofstream(dir.file("s.scad")) << scad << "\n";
    std::string log;
    ASSERT_EQ(test::run_command("openscad -o " + dir.file("s.off") + " " + dir.file("s.scad"), &log), 0) << log;
    std::ifstream off(dir.file("s.off"));
    std::string magic;
    size_t nv = 0, nf = 0, ne = 0;
    off >> magic >> nv >> nf >> ne;
    corners.assign(nv, {});
    for (Vec3& p : corners) off >> p.x >> p.y >> p.z;
    volume = 0;
    for (size_t f = 0; f < nf; ++f) {
        size_t k = 0;
        off >> k;
        std::vector<size_t> idx(k);
        for (size_t& i : idx) off >> i;
        for (size_t i = 2; i < k; ++i) volume += dot(corners[idx[0]], cross(corners[idx[i - 1]], corners[idx[i]])) / 6;
    }
    volume = std::fabs(volume);
}

// Faceted evaluation of a smooth-read leaf is the polyhedron openscad itself makes: the same
// corners (its OFF keeps about 6 digits) and the same volume.
void expect_openscads_facets(const Primitive& leaf, const std::string& scad, double fn = 0) {
    Tree t;
    t.root = t.add_leaf(leaf);
    ground_truth::EvaluateOptions o = no_cache();
    o.mode = ground_truth::Tessellation::Faceted;
    o.fn = fn;
    ground_truth::EvaluatedMesh m;
    ASSERT_TRUE(ground_truth::evaluate(t, o, m).ok);
    std::vector<Vec3> corners;
    double volume = 0;
    openscad_off(scad, corners, volume);
    EXPECT_EQ(corners.size(), m.mesh.vertices.size()) << scad;
    for (const Vec3& p : corners) {
        double nearest = kInfinity;
        for (const Vec3& q : m.mesh.vertices) nearest = std::min(nearest, length(p - q));
        ASSERT_LE(nearest, 1e-4) << scad << ": " << p.x << " " << p.y << " " << p.z;
    }
    EXPECT_NEAR(volume, m.volume, 1e-5 * m.volume) << scad;
}

TEST(GroundTruth, FacetedLeavesAreOpenScadsTessellation) {
    expect_openscads_facets(test::make_leaf(PrimitiveKind::Sphere, Affine::scaling({5, 5, 5}), 0), "sphere(r = 5);");
    Primitive cone = test::make_leaf(PrimitiveKind::Cone, Affine::scaling({4, 4, 3}), 0);
    cone.cone_r0 = 0.5, cone.cone_r1 = 1;
    expect_openscads_facets(cone, "cylinder(h = 3, r1 = 2, r2 = 4);");
    Primitive torus = test::make_leaf(PrimitiveKind::Torus, Affine::scaling({10, 10, 10}), 0);
    torus.torus_minor = 0.3;
    expect_openscads_facets(torus, "rotate_extrude() translate([10, 0]) circle(r = 3);");
    expect_openscads_facets(torus, "rotate_extrude($fn = 5) translate([10, 0]) circle(r = 3);", 5);
}

TEST(GroundTruth, CachesByTreeAndRejectsDamagedFiles) {
    test::TempDir dir;
    Tree t = test::two_leaves(NodeKind::Difference, test::make_leaf(PrimitiveKind::Box, {}, 0),
                              test::make_leaf(PrimitiveKind::Sphere, Affine::scaling({0.6, 0.6, 0.6}), 1));
    ground_truth::EvaluateOptions o;
    o.cache_dir = dir.path() + "/cache";
    ground_truth::EvaluatedMesh first, second, third;
    ASSERT_TRUE(ground_truth::evaluate(t, o, first).ok);
    EXPECT_FALSE(first.from_cache);
    ASSERT_TRUE(std::filesystem::exists(first.cache_file));
    ASSERT_TRUE(ground_truth::evaluate(t, o, second).ok);
    EXPECT_TRUE(second.from_cache);
    EXPECT_EQ(second.mesh.triangles, first.mesh.triangles);
    EXPECT_EQ(second.face_leaf, first.face_leaf);
    EXPECT_EQ(second.volume, first.volume);
    // A truncated file is not trusted: evaluated again and rewritten.
    std::filesystem::resize_file(first.cache_file, std::filesystem::file_size(first.cache_file) - 5);
    ASSERT_TRUE(ground_truth::evaluate(t, o, third).ok);
    EXPECT_FALSE(third.from_cache);
    EXPECT_EQ(third.volume, first.volume);
    // Any change that changes the solid changes the key; a colour does not.
    Tree moved = t;
    moved.primitives[1].transform.m[0][3] = 1e-9;
    EXPECT_NE(ground_truth::evaluation_key(moved, o, 1e-3), ground_truth::evaluation_key(t, o, 1e-3));
    Tree recoloured = t;
    recoloured.primitives[1].color.r = 0;
    EXPECT_EQ(ground_truth::evaluation_key(recoloured, o, 1e-3), ground_truth::evaluation_key(t, o, 1e-3));
    EXPECT_NE(ground_truth::evaluation_key(t, o, 2e-3), ground_truth::evaluation_key(t, o, 1e-3));
}

TEST(GroundTruth, MillionDeepChainsDoNotRecurse) {
    Tree t;
    uint32_t node = t.add_leaf(test::make_leaf(PrimitiveKind::Box, {}, 0));
    for (int i = 0; i < 1000000; ++i) node = t.add_operation(i % 2 ? NodeKind::Union : NodeKind::Intersection, {node});
    t.root = node;
    ground_truth::EvaluatedMesh m;
    ASSERT_TRUE(ground_truth::evaluate(t, no_cache(), m).ok);
    EXPECT_NEAR(m.volume, 1, 1e-15);
}

TEST(GroundTruth, EmptyOperandsAndEmptyModels) {
    Tree empty;
    ground_truth::EvaluatedMesh m;
    ASSERT_TRUE(ground_truth::evaluate(empty, no_cache(), m).ok);
    EXPECT_TRUE(m.mesh.triangles.empty());
    // Disjoint intersection: empty, not an error.
    Tree t = test::two_leaves(NodeKind::Intersection, test::make_leaf(PrimitiveKind::Box, {}, 0),
                              test::make_leaf(PrimitiveKind::Box, Affine::translation({3, 0, 0}), 1));
    ASSERT_TRUE(ground_truth::evaluate(t, no_cache(), m).ok);
    EXPECT_TRUE(m.mesh.triangles.empty());
    EXPECT_EQ(m.volume, 0);
}

TEST(GroundTruth, BrokenLeafMeshIsAnErrorNamingTheLeaf) {
    Tree t;
    TriangleMesh open;  // a tetrahedron missing a face
    open.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    open.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}};
    t.meshes.push_back(open);
    Primitive p = test::make_leaf(PrimitiveKind::Mesh, {}, 0);
    p.shape = 0;
    p.where.object = "Broken001";
    t.root = t.add_leaf(p);
    ground_truth::EvaluatedMesh m;
    Status st = ground_truth::evaluate(t, no_cache(), m);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("Broken001"), std::string::npos) << st.to_string();
    EXPECT_NE(st.message.find("not closed"), std::string::npos) << st.message;
}

// Two cubes sharing only an edge have no manifold union: CGAL declines and the error says so.
TEST(GroundTruth, NonManifoldResultIsAClearError) {
    Tree t = test::two_leaves(NodeKind::Union, test::make_leaf(PrimitiveKind::Box, {}, 0),
                              test::make_leaf(PrimitiveKind::Box, Affine::translation({1, 1, 0}), 1));
    ground_truth::EvaluatedMesh m;
    Status st = ground_truth::evaluate(t, no_cache(), m);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("manifold"), std::string::npos) << st.message;
    EXPECT_NE(st.to_string().find("leaf1"), std::string::npos) << st.to_string();
}

}  // namespace
}  // namespace csgray
