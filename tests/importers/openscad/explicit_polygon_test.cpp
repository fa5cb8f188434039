// The fidelity rule's exception (csg_reader.h, kPolygonMaxFn): in the smooth fidelity a sphere,
// cylinder or rotate_extrude()d circle with an explicitly small $fn is the polygon OpenSCAD
// meshes, exactly as the faceted fidelity reads it (whose facets faceted_fidelity_test proves
// equal to openscad's own export); a larger $fn or a $fa/$fs-derived count stays a quadric.
#include <gtest/gtest.h>

#include <string>

#include "core/tree.h"
#include "geometry/openscad_facets.h"
#include "importers/openscad/csg_reader.h"

using namespace csgray;
using namespace csgray::openscad;

namespace {

Tree read(const std::string& text, Fidelity fidelity) {
    CsgReadOptions o;
    o.fidelity = fidelity;
    Tree t;
    Status s = parse_csg(text, "in.csg", t, nullptr, o);
    EXPECT_TRUE(s.ok) << s.to_string();
    return t;
}

const Primitive& only_leaf(const Tree& t) {
    EXPECT_EQ(t.primitives.size(), 1u);
    return t.primitives.at(0);
}

// The same polyhedron, half-space by half-space, as the faceted fidelity makes.
void expect_faceted_in_smooth(const std::string& text) {
    SCOPED_TRACE(text);
    Tree smooth = read(text, Fidelity::Smooth), faceted = read(text, Fidelity::Faceted);
    const Primitive& s = only_leaf(smooth);
    const Primitive& f = only_leaf(faceted);
    ASSERT_EQ(s.kind, PrimitiveKind::ConvexPolyhedron);
    ASSERT_EQ(f.kind, PrimitiveKind::ConvexPolyhedron);
    const ConvexPolyhedron& a = smooth.polyhedra.at(s.shape);
    const ConvexPolyhedron& b = faceted.polyhedra.at(f.shape);
    ASSERT_EQ(a.planes.size(), b.planes.size());
    for (size_t i = 0; i < a.planes.size(); ++i) {
        EXPECT_EQ(a.planes[i].normal.x, b.planes[i].normal.x);
        EXPECT_EQ(a.planes[i].normal.y, b.planes[i].normal.y);
        EXPECT_EQ(a.planes[i].normal.z, b.planes[i].normal.z);
        EXPECT_EQ(a.planes[i].offset, b.planes[i].offset);
    }
}

}  // namespace

TEST(ExplicitPolygon, SmallFnSpheresAndCylindersAreTheirFacets) {
    expect_faceted_in_smooth("cylinder($fn = 6, $fa = 12, $fs = 2, h = 3, r1 = 5, r2 = 5, center = false);");
    expect_faceted_in_smooth("cylinder($fn = 4, $fa = 12, $fs = 2, h = 3, r1 = 5, r2 = 0, center = true);");
    expect_faceted_in_smooth("sphere($fn = 5, $fa = 12, $fs = 2, r = 2);");
    expect_faceted_in_smooth("sphere($fn = 8, $fa = 12, $fs = 2, r = 2);");
    expect_faceted_in_smooth("sphere($fn = 1, $fa = 12, $fs = 2, r = 2);");  // OpenSCAD's 3 fragments
}

TEST(ExplicitPolygon, LargerOrDerivedFragmentCountsStayQuadrics) {
    EXPECT_EQ(only_leaf(read("sphere($fn = 9, $fa = 12, $fs = 2, r = 2);", Fidelity::Smooth)).kind,
              PrimitiveKind::Sphere);
    EXPECT_EQ(only_leaf(read("sphere($fn = 0, $fa = 60, $fs = 2, r = 2);", Fidelity::Smooth)).kind,
              PrimitiveKind::Sphere);  // 6 fragments from $fa: an approximation, not a polygon
    EXPECT_EQ(only_leaf(read("cylinder($fn = 64, $fa = 12, $fs = 2, h = 1, r1 = 1, r2 = 1, center = false);",
                             Fidelity::Smooth)).kind,
              PrimitiveKind::Cone);
}

TEST(ExplicitPolygon, SmallFnRotateExtrudeIsNoTorus) {
    const std::string torus =
        "rotate_extrude(angle = 360, convexity = 2, $fn = FN, $fa = 12, $fs = 2) {"
        " multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {"
        " circle($fn = CN, $fa = 12, $fs = 2, r = 1); } }";
    auto with = [&](const std::string& fn, const std::string& cn) {
        std::string t = torus;
        t.replace(t.find("FN"), 2, fn);
        t.replace(t.find("CN"), 2, cn);
        return t;
    };
    // Evaluated, the torus is a Torus leaf and the polygonal ring a mesh of OpenSCAD's facets.
    Tree t;
    EXPECT_EQ(only_leaf(read(with("0", "0"), Fidelity::Smooth)).kind, PrimitiveKind::Torus);
    EXPECT_EQ(only_leaf(read(with("32", "12"), Fidelity::Smooth)).kind, PrimitiveKind::Torus);
    const Tree ring = read(with("3", "0"), Fidelity::Smooth);  // a triangular ring
    ASSERT_EQ(only_leaf(ring).kind, PrimitiveKind::Mesh);
    const Tree tube = read(with("0", "6"), Fidelity::Smooth);  // a hexagonal tube
    ASSERT_EQ(only_leaf(tube).kind, PrimitiveKind::Mesh);
    // 3 sweep fragments of a circle from $fa/$fs (5 points at r = 1): 15 vertices; 30 of a hexagon.
    EXPECT_EQ(ring.meshes.at(0).vertices.size(), 3u * 5u);
    EXPECT_EQ(tube.meshes.at(0).vertices.size(), size_t(geometry::openscad_fragments(6, 0, 2, 12)) * 6u);
}
