// Stored shapes are tessellated as FreeCAD's view providers tessellate them: a chord deflection
// of Deviation percent of the mean bounding-box side and AngularDeflection degrees, per object
// from GuiDocument.xml, else FreeCAD's defaults (0.5 %, 28.5 deg). Judged on FreeCAD's own
// cylinder (primitives.FCStd: radius 2, height 5, at (15, 0, 0) turned 60 deg about x) by the
// number of segments on its rim against what the two tolerances demand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdio>
#include <map>

#include "brep_pool_support.h"
#include "importers/freecad/fcstd_reader.h"

namespace csgray {
namespace {

using namespace test::brep;

constexpr double kRadius = 2, kHeight = 5;
const double kPi = std::acos(-1.0);

// Vertices on the cylinder's top rim, in world space.
size_t rim_vertices(const TriangleMesh& m) {
    const Vec3 origin{15, 0, 0};
    const Vec3 axis{0, -std::sin(kPi / 3), std::cos(kPi / 3)};
    size_t n = 0;
    for (const Vec3& v : m.vertices) {
        Vec3 d = v - origin;
        double t = dot(d, axis);
        double radial = length(d - axis * t);
        if (std::fabs(t - kHeight) < 1e-6 && std::fabs(radial - kRadius) < 1e-6) ++n;
    }
    return n;
}

// The fewest segments a circle of kRadius may have under a chord deflection of Deviation
// percent of the mean box side: the sagitta r (1 - cos(pi / n)) within the deflection.
size_t fewest_segments(double deviation) {
    // The cylinder's box, exact for this rotation about x: 2r by (h sin 60 + 2r cos 60) by
    // (h cos 60 + 2r sin 60).
    const double s = std::sin(kPi / 3), c = std::cos(kPi / 3);
    const double chord = (2 * kRadius + (kHeight * s + 2 * kRadius * c) + (kHeight * c + 2 * kRadius * s)) / 300 * deviation;
    return chord >= 2 * kRadius ? 1 : size_t(std::ceil(kPi / std::acos(1 - chord / kRadius) - 1e-9));
}

std::string cylinder_brep() {
    for (const auto& [name, bytes] : fixture_breps("primitives.FCStd"))
        if (name == "PartShape1.brp") return bytes;
    return {};
}

// Each object's rim segments after reading a document of cylinders with these view providers.
std::map<std::string, size_t> rim_segments(const std::vector<std::string>& objects, const std::vector<ViewTolerance>& views) {
    const std::string cylinder = cylinder_brep();
    EXPECT_FALSE(cylinder.empty());
    test::TempDir dir;
    const std::string path = dir.file("tolerances.FCStd");
    std::vector<test::fcstd::Obj> objs;
    test::fcstd::Entries shapes;
    for (size_t k = 0; k < objects.size(); ++k) {
        const std::string file = "PartShape" + std::to_string(k) + ".brp";
        objs.push_back({"Part::Feature", objects[k], shape_property(file)});
        shapes.emplace_back(file, cylinder);
    }
    write_document(path, objs, shapes, gui_document(views));
    Tree tree;
    Status st = freecad::read_fcstd_file(path, tree);
    EXPECT_TRUE(st.ok) << st.to_string();
    std::map<std::string, size_t> out;
    for (const Primitive& p : tree.primitives)
        if (p.kind == PrimitiveKind::Mesh) out[p.where.object] = rim_vertices(tree.meshes[p.shape]);
    return out;
}

TEST(BrepTolerance, FollowsEachObjectsDeviation) {
    // "Default" has no view provider entry: FreeCAD's 0.5 %.
    auto n = rim_segments({"Default", "Fine", "Coarse"}, {{"Fine", 0.1, 28.5}, {"Coarse", 2.0, 28.5}});
    ASSERT_EQ(n.size(), 3u);
    for (const auto& [object, deviation] : std::map<std::string, double>{{"Default", 0.5}, {"Fine", 0.1}, {"Coarse", 2.0}}) {
        SCOPED_TRACE(object);
        const size_t fewest = fewest_segments(deviation);
        EXPECT_GE(n[object], fewest);          // the tolerance holds
        // And it is FreeCAD's, not a much finer one (csgray's earlier 5e-4 of the diagonal gave
        // about 45 on this rim by the chord alone), unless the 28.5 deg angle asks for more.
        EXPECT_LE(n[object], std::max<size_t>(2 * fewest + 2, 720 / 28.5 + 2));
    }
    EXPECT_GT(n["Fine"], n["Default"]);
    EXPECT_GT(n["Default"], n["Coarse"]);
}

TEST(BrepTolerance, FollowsEachObjectsAngularDeflection) {
    // FreeCAD's deviation, a finer angle: more segments, but never a turn finer than half the
    // angle between neighbouring segments.
    auto n = rim_segments({"Sharp", "Round"}, {{"Sharp", 0.5, 28.5}, {"Round", 0.5, 5}});
    ASSERT_EQ(n.size(), 2u);
    EXPECT_GT(n["Round"], n["Sharp"]);
    EXPECT_GE(n["Round"], fewest_segments(0.5));
    EXPECT_LE(n["Round"], size_t(720 / 5 + 2));
}

TEST(BrepTolerance, ValuesBeyondFreeCADsBoundsAreClamped) {
    // FreeCAD keeps Deviation in [0.01, 100] and AngularDeflection in [1, 180] deg; a file asking
    // for 1e-9 % and 0.001 deg would make OCCT mesh for ever.
    auto n = rim_segments({"Tiny"}, {{"Tiny", 1e-9, 0.001}});
    ASSERT_EQ(n.size(), 1u);
    EXPECT_GE(n["Tiny"], fewest_segments(0.01));
    EXPECT_LE(n["Tiny"], size_t(720 / 1 + 2));
}

}  // namespace
}  // namespace csgray
