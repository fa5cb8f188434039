// The .FCStd writer's decisions, checked without FreeCAD: which leaf becomes which Part object,
// that its parameters and Placement describe the same solid as the csgray leaf (corners and
// surface points mapped both ways), names from provenance, and the archive's contents.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <cmath>
#include <random>

#include "exporters/freecad/fcstd_objects.h"
#include "exporters/freecad/fcstd_writer.h"
#include "exporters/freecad/placement.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using namespace exporters::freecad;

Matrix3 rotation_of(const std::array<double, 4>& q) {
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
             {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
             {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

Vec3 place(const Placement& p, Vec3 v) { return p.position + rotate(rotation_of(p.q), v); }

double value(const FcObject& o, const std::string& name) {
    for (const FloatProperty& f : o.floats)
        if (f.name == name) return f.value;
    ADD_FAILURE() << o.name << " has no " << name;
    return 0;
}

Affine rotation_affine(std::mt19937_64& rng) {
    std::normal_distribution<double> n;
    std::array<double, 4> q{n(rng), n(rng), n(rng), n(rng)};
    double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& c : q) c /= len;
    Matrix3 r = rotation_of(q);
    Affine a;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a.m[i][j] = r[i][j];
    return a;
}

FcPlan plan_of(const Primitive& p) {
    Tree tree;
    tree.root = tree.add_leaf(p);
    FcPlan plan;
    EXPECT_TRUE(plan_document(tree, plan).ok);
    EXPECT_EQ(plan.objects.size(), 1u);
    return plan;
}

TEST(FreecadPlacement, QuaternionsReproduceRandomRotations) {
    std::mt19937_64 rng(5);
    for (int i = 0; i < 200; ++i) {
        Affine a = rotation_affine(rng);
        Matrix3 r;
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) r[k][j] = a.m[k][j];
        Matrix3 back = rotation_of(quaternion_of(r));
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(back[k][j], r[k][j], 1e-12);
        EXPECT_GE(quaternion_of(r)[3], 0);  // FreeCAD's sign convention
    }
}

TEST(FreecadPlan, RotatedScaledAndMirroredBoxesStayPartBoxes) {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 100; ++i) {
        Vec3 s{0.5 + i % 3, i % 2 ? -1.5 : 2.0, i % 5 == 0 ? -0.7 : 0.9};
        Primitive p;
        p.transform = Affine::translation({1, -2, 3}) * rotation_affine(rng) * Affine::scaling(s);
        const FcObject o = plan_of(p).objects[0];
        ASSERT_EQ(o.type, "Part::Box");
        Vec3 size{value(o, "Length"), value(o, "Width"), value(o, "Height")};
        EXPECT_NEAR(size.x * size.y * size.z, std::fabs(s.x * s.y * s.z), 1e-9);
        // FreeCAD's box corners are the leaf's corners, as sets.
        for (int c = 0; c < 8; ++c) {
            Vec3 fc = place(o.placement, {size.x * (c & 1), size.y * ((c >> 1) & 1), size.z * ((c >> 2) & 1)});
            double best = 1e9;
            for (int d = 0; d < 8; ++d) best = std::min(best, length(fc - p.transform.point({double(d & 1), double((d >> 1) & 1), double((d >> 2) & 1)})));
            EXPECT_LT(best, 1e-9) << "corner " << c;
        }
    }
}

TEST(FreecadPlan, AnySphereIsASphereOrAnEllipsoidOnTheSameSurface) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0.3, 2.0);
    for (int i = 0; i < 100; ++i) {
        Primitive p;
        p.kind = PrimitiveKind::Sphere;
        p.transform = Affine::translation({0.5, 1, -1}) * rotation_affine(rng) * Affine::scaling({u(rng), u(rng), -u(rng)}) * rotation_affine(rng);
        const FcObject o = plan_of(p).objects[0];
        ASSERT_EQ(o.type, "Part::Ellipsoid");  // a shear is no obstacle for an ellipsoid
        Vec3 radii{value(o, "Radius2"), value(o, "Radius3"), value(o, "Radius1")};
        const Affine inv = inverse(p.transform);
        std::normal_distribution<double> n;
        for (int k = 0; k < 20; ++k) {
            Vec3 d = normalize(Vec3{n(rng), n(rng), n(rng)});
            Vec3 world = place(o.placement, {radii.x * d.x, radii.y * d.y, radii.z * d.z});
            EXPECT_NEAR(length(inv.point(world)), 1.0, 1e-9);
        }
    }
    Primitive round;
    round.kind = PrimitiveKind::Sphere;
    round.transform = Affine::scaling({2, 2, 2});
    EXPECT_EQ(plan_of(round).objects[0].type, "Part::Sphere");
}

TEST(FreecadPlan, ConesKeepRadiiAndFlipWithAMirrorAlongTheAxis) {
    Primitive p;
    p.kind = PrimitiveKind::Cone;
    p.cone_r0 = 1, p.cone_r1 = 0.25;
    p.transform = Affine::translation({0, 0, 5}) * Affine::scaling({2, 2, -3});  // z from 5 down to 2
    FcObject o = plan_of(p).objects[0];
    ASSERT_EQ(o.type, "Part::Cone");
    // FreeCAD's ends (centre, radius) are the leaf's: radius 2 at z = 5, 0.5 at z = 2.
    const Vec3 bottom = place(o.placement, {0, 0, 0}), top = place(o.placement, {0, 0, value(o, "Height")});
    const bool same = length(bottom - Vec3{0, 0, 5}) < 1e-12 && std::fabs(value(o, "Radius1") - 2) < 1e-12 &&
                      length(top - Vec3{0, 0, 2}) < 1e-12 && std::fabs(value(o, "Radius2") - 0.5) < 1e-12;
    const bool flipped = length(bottom - Vec3{0, 0, 2}) < 1e-12 && std::fabs(value(o, "Radius1") - 0.5) < 1e-12 &&
                         length(top - Vec3{0, 0, 5}) < 1e-12 && std::fabs(value(o, "Radius2") - 2) < 1e-12;
    EXPECT_TRUE(same || flipped) << "bottom " << bottom.z << " top " << top.z;
    EXPECT_DOUBLE_EQ(value(o, "Height"), 3);
    p.cone_r1 = 1;
    EXPECT_EQ(plan_of(p).objects[0].type, "Part::Cylinder");
    p.transform = Affine::scaling({2, 1, 1});  // elliptic: no Part primitive
    EXPECT_EQ(plan_of(p).objects[0].type, "Part::Feature");
    Primitive t;
    t.kind = PrimitiveKind::Torus;
    t.torus_minor = 0.25;
    t.transform = Affine::scaling({2, 2, 2});
    o = plan_of(t).objects[0];
    ASSERT_EQ(o.type, "Part::Torus");
    EXPECT_DOUBLE_EQ(value(o, "Radius1"), 2);
    EXPECT_DOUBLE_EQ(value(o, "Radius2"), 0.5);
}

TEST(FreecadPlan, NamesComeFromProvenanceAndOperationsFollowFreeCAD) {
    Tree tree;
    Primitive a, b, c;
    a.where.object = "Box (Brick)";
    Primitive odd;
    odd.where.object = "2 odd-name";
    b.where.object = "Box001";
    c.kind = PrimitiveKind::Sphere;
    c.where = {"m.csg", 3, 7, ""};
    const uint32_t la = tree.add_leaf(a), lb = tree.add_leaf(b), lc = tree.add_leaf(c), lo = tree.add_leaf(odd);
    const uint32_t single = tree.add_operation(NodeKind::Union, {lc});
    tree.root = tree.add_operation(NodeKind::Union, {tree.add_operation(NodeKind::Difference, {la, lb, single}), lo});
    FcPlan plan;
    ASSERT_TRUE(plan_document(tree, plan).ok);
    std::vector<std::string> names;
    for (const FcObject& o : plan.objects) names.push_back(o.name);
    // The one-child union is its child; the two tools are fused into the Cut's one Tool.
    EXPECT_EQ(names, (std::vector<std::string>{"Box", "Box001", "Sphere", "Fusion", "Cut", "_2_odd_name", "Fusion001"}));
    EXPECT_EQ(plan.objects[0].label, "Brick");  // the importer's "Name (Label)" split back
    EXPECT_EQ(plan.objects[2].label2, "m.csg:3:7");
    EXPECT_EQ(plan.objects[4].base, "Box");
    EXPECT_EQ(plan.objects[4].tool, "Fusion");
    EXPECT_TRUE(plan.objects[6].visible);
    EXPECT_FALSE(plan.objects[4].visible);
    EXPECT_FALSE(plan.objects[0].visible);
}

TEST(FcstdWriter, ArchiveHoldsTheDocumentAndOneBrepPerFeature) {
    Tree tree = test::random_tree(3, {6, 6, 0.2, 1.0});
    std::string archive;
    exporters::FcstdReport report;
    ASSERT_TRUE(exporters::write_fcstd_bytes(tree, archive, {}, &report).ok);
    EXPECT_EQ(archive.substr(0, 2), "PK");
    EXPECT_GE(report.objects, 6u);
    // Every Part::Feature names a shape file that is in the archive (zip keeps names in clear).
    FcPlan plan;
    ASSERT_TRUE(plan_document(tree, plan).ok);
    size_t features = 0;
    for (const FcObject& o : plan.objects)
        if (o.type == "Part::Feature") {
            ++features;
            EXPECT_NE(archive.find(o.shape_file), std::string::npos) << o.shape_file;
        }
    EXPECT_EQ(features, report.brep_features);
    EXPECT_NE(archive.find("Document.xml"), std::string::npos);
    EXPECT_NE(archive.find("GuiDocument.xml"), std::string::npos);
}

TEST(FcstdWriter, OpenMeshesAreRefusedByName) {
    Tree tree;
    TriangleMesh open;
    open.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    open.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}};  // a tetrahedron without its fourth face
    tree.meshes.push_back(open);
    Primitive p;
    p.kind = PrimitiveKind::Mesh;
    p.shape = 0;
    p.where.object = "Leaky";
    tree.root = tree.add_leaf(p);
    std::string archive;
    Status st = exporters::write_fcstd_bytes(tree, archive);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("Leaky"), std::string::npos) << st.to_string();
}

}  // namespace
}  // namespace csgray
