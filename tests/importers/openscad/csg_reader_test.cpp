// The OpenSCAD .csg reader: node kinds and their transforms, colours, provenance, n-ary
// structure, OpenSCAD's empty-child and modifier semantics (each case checked against
// openscad 2021.01, see csg_reader.cpp), polyhedra, every error path, and robustness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/tree.h"
#include "importers/openscad/csg_reader.h"

using namespace csgray;
using namespace csgray::openscad;

namespace {

Status parse(const std::string& text, Tree& t, Diagnostics* w = nullptr, const CsgReadOptions& o = {}) {
    return parse_csg(text, "in.csg", t, w, o);
}

Tree parse_ok(const std::string& text, Diagnostics* w = nullptr) {
    Tree t;
    Status s = parse(text, t, w);
    EXPECT_TRUE(s.ok) << s.to_string();
    return t;
}

std::string error_of(const std::string& text, const CsgReadOptions& o = {}) {
    Tree t;
    Status s = parse(text, t, nullptr, o);
    EXPECT_FALSE(s.ok) << "parsed without error: " << text;
    return s.to_string();
}

bool has_warning(const Diagnostics& w, const std::string& part) {
    for (const Diagnostic& s : w)
        if (s.to_string().find(part) != std::string::npos) return true;
    return false;
}

// Every operation has >= 1 child, indices are in range, and every node is reached exactly once
// from the root (no garbage, no sharing). Iterative: also used on the deep trees.
void expect_valid(const Tree& t) {
    if (t.root == kNoIndex) {
        EXPECT_TRUE(t.nodes.empty());
        EXPECT_TRUE(t.primitives.empty());
        return;
    }
    ASSERT_LT(t.root, t.nodes.size());
    std::vector<int> seen(t.nodes.size(), 0);
    std::vector<uint32_t> stack{t.root};
    while (!stack.empty()) {
        uint32_t n = stack.back();
        stack.pop_back();
        ASSERT_LT(n, t.nodes.size());
        ASSERT_EQ(seen[n]++, 0) << "node reached twice";
        const TreeNode& node = t.nodes[n];
        if (node.kind == NodeKind::Leaf) {
            ASSERT_LT(node.primitive, t.primitives.size());
            const Primitive& p = t.primitives[node.primitive];
            EXPECT_TRUE(p.transform.finite());
            EXPECT_NE(p.transform.determinant(), 0.0);
            if (p.kind == PrimitiveKind::ConvexPolyhedron) {
                EXPECT_LT(p.shape, t.polyhedra.size());
            }
            if (p.kind == PrimitiveKind::Mesh) {
                EXPECT_LT(p.shape, t.meshes.size());
            }
        } else {
            EXPECT_GE(node.children.size(), 1u);
            for (uint32_t c : node.children) stack.push_back(c);
        }
    }
    for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "unreachable node " << i;
}

// "U(B0,D(S1,C2))": kind letters with the input_index of each leaf.
std::string shape(const Tree& t, uint32_t n) {
    const TreeNode& node = t.nodes[n];
    if (node.kind == NodeKind::Leaf) {
        const Primitive& p = t.primitives[node.primitive];
        const char* k = p.kind == PrimitiveKind::Box      ? "B"
                        : p.kind == PrimitiveKind::Sphere ? "S"
                        : p.kind == PrimitiveKind::Cone   ? "C"
                        : p.kind == PrimitiveKind::Mesh   ? "M"
                                                          : "P";
        return k + std::to_string(p.input_index);
    }
    std::string s = node.kind == NodeKind::Union ? "U(" : node.kind == NodeKind::Intersection ? "I(" : "D(";
    for (size_t i = 0; i < node.children.size(); ++i) s += (i ? "," : "") + shape(t, node.children[i]);
    return s + ")";
}

std::string shape_of(const std::string& text) {
    Tree t = parse_ok(text);
    expect_valid(t);
    return t.empty() ? "empty" : shape(t, t.root);
}

const Primitive& only_primitive(const Tree& t) {
    EXPECT_EQ(t.primitives.size(), 1u);
    EXPECT_NE(t.root, kNoIndex);
    return t.primitives.at(0);
}

void expect_affine(const Affine& got, const Affine& want, double tol = 1e-12) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(got.m[i][j], want.m[i][j], tol) << "entry " << i << "," << j;
}

Affine rows(std::array<std::array<double, 4>, 3> m) {
    Affine a;
    a.m = m;
    return a;
}

double mesh_volume(const TriangleMesh& m) {
    double v = 0;
    for (const auto& t : m.triangles) v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
    return v / 6;
}

// Every face written in the other winding convention.
std::string reversed_faces(const std::vector<std::vector<int>>& faces) {
    std::string s = "[";
    for (size_t f = 0; f < faces.size(); ++f) {
        s += f ? ", [" : "[";
        for (size_t i = 0; i < faces[f].size(); ++i) s += (i ? ", " : "") + std::to_string(faces[f][faces[f].size() - 1 - i]);
        s += "]";
    }
    return s + "]";
}

std::string faces_text(const std::vector<std::vector<int>>& faces) {
    std::string s = "[";
    for (size_t f = 0; f < faces.size(); ++f) {
        s += f ? ", [" : "[";
        for (size_t i = 0; i < faces[f].size(); ++i) s += (i ? ", " : "") + std::to_string(faces[f][i]);
        s += "]";
    }
    return s + "]";
}

const char* kCubePoints = "[[0, 0, 0], [10, 0, 0], [10, 7, 0], [0, 7, 0], [0, 0, 5], [10, 0, 5], [10, 7, 5], [0, 7, 5]]";
// OpenSCAD's documentation cube: quads, clockwise seen from outside.
const std::vector<std::vector<int>> kCubeFaces = {{0, 1, 2, 3}, {4, 5, 1, 0}, {7, 6, 5, 4},
                                                  {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}};

// An L-shaped prism: concave, with non-convex 6-gon caps.
const char* kLPoints =
    "[[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0],"
    " [0, 0, 1], [2, 0, 1], [2, 1, 1], [1, 1, 1], [1, 2, 1], [0, 2, 1]]";
const std::vector<std::vector<int>> kLFaces = {  // counter-clockwise seen from outside
    {5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}, {0, 1, 7, 6}, {1, 2, 8, 7},
    {2, 3, 9, 8},       {3, 4, 10, 9},       {4, 5, 11, 10}, {5, 0, 6, 11}};

}  // namespace

// ---------------------------------------------------------------- primitives and transforms

TEST(CsgReader, CubeCenteredTransformAndProvenance) {
    Tree t = parse_ok("\n  cube(size = [1, 2, 3], center = true);\n");
    const Primitive& p = only_primitive(t);
    EXPECT_EQ(p.kind, PrimitiveKind::Box);
    expect_affine(p.transform, rows({{{1, 0, 0, -0.5}, {0, 2, 0, -1}, {0, 0, 3, -1.5}}}));
    EXPECT_EQ(p.where.to_string(), "in.csg:2:3");
    EXPECT_EQ(p.input_index, 0u);
    EXPECT_FALSE(p.has_color);
    EXPECT_EQ(t.nodes[t.root].kind, NodeKind::Leaf);
}

TEST(CsgReader, CubeScalarPositionalAndDefaults) {
    Tree a = parse_ok("cube(2);");
    expect_affine(only_primitive(a).transform, Affine::scaling({2, 2, 2}));
    Tree b = parse_ok("cube(4, true);");
    expect_affine(only_primitive(b).transform, rows({{{4, 0, 0, -2}, {0, 4, 0, -2}, {0, 0, 4, -2}}}));
    Tree c = parse_ok("cube();");
    expect_affine(only_primitive(c).transform, Affine{});
    // center must be the boolean true: OpenSCAD ignores center = 1.
    Tree d = parse_ok("cube(size = 2, center = 1);");
    expect_affine(only_primitive(d).transform, Affine::scaling({2, 2, 2}));
    Diagnostics w;
    Tree e = parse_ok("cube(size = [1, 2]);", &w);
    expect_affine(only_primitive(e).transform, Affine{});
    EXPECT_TRUE(has_warning(w, "in.csg:1:13: cube size is neither"));
}

TEST(CsgReader, SphereRadiusDiameterAndTessellationArguments) {
    Tree a = parse_ok("sphere($fn = 12, $fa = 12, $fs = 2, r = 2);");
    EXPECT_EQ(only_primitive(a).kind, PrimitiveKind::Sphere);
    expect_affine(only_primitive(a).transform, Affine::scaling({2, 2, 2}));
    Tree b = parse_ok("sphere(d = 5);");
    expect_affine(only_primitive(b).transform, Affine::scaling({2.5, 2.5, 2.5}));
    Tree c = parse_ok("sphere(3);");
    expect_affine(only_primitive(c).transform, Affine::scaling({3, 3, 3}));
    Diagnostics w;
    Tree d = parse_ok("sphere(r = 1, d = 4);", &w);  // OpenSCAD: the diameter wins, with a warning
    expect_affine(only_primitive(d).transform, Affine::scaling({2, 2, 2}));
    EXPECT_TRUE(has_warning(w, "in.csg:1:1: ignoring radius 'r'"));
}

TEST(CsgReader, CylinderIsAConeFrustum) {
    Tree a = parse_ok("cylinder($fn = 0, $fa = 12, $fs = 2, h = 3, r1 = 1, r2 = 0, center = true);");
    const Primitive& p = only_primitive(a);
    EXPECT_EQ(p.kind, PrimitiveKind::Cone);
    expect_affine(p.transform, rows({{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 3, -1.5}}}));
    EXPECT_EQ(p.cone_r0, 1.0);
    EXPECT_EQ(p.cone_r1, 0.0);

    Tree b = parse_ok("cylinder(h = 2, r1 = 1, r2 = 4);");
    expect_affine(b.primitives.at(0).transform, Affine::scaling({4, 4, 2}));
    EXPECT_EQ(b.primitives[0].cone_r0, 0.25);
    EXPECT_EQ(b.primitives[0].cone_r1, 1.0);

    Tree c = parse_ok("cylinder(2, 1, 3);");  // positional: h, r1, r2
    expect_affine(c.primitives.at(0).transform, Affine::scaling({3, 3, 2}));
    EXPECT_NEAR(c.primitives[0].cone_r0, 1.0 / 3, 1e-15);

    Tree d = parse_ok("cylinder(h = 1, d = 4);");
    expect_affine(d.primitives.at(0).transform, Affine::scaling({2, 2, 1}));
    EXPECT_EQ(d.primitives[0].cone_r0, 1.0);
    EXPECT_EQ(d.primitives[0].cone_r1, 1.0);

    Diagnostics w;  // verified: r = 3, r1 = 1 gives r1 = 1, r2 = 3 and a warning
    Tree e = parse_ok("cylinder(h = 2, r = 3, r1 = 1);", &w);
    EXPECT_NEAR(e.primitives.at(0).cone_r0, 1.0 / 3, 1e-15);
    EXPECT_EQ(e.primitives[0].cone_r1, 1.0);
    EXPECT_TRUE(has_warning(w, "ambiguous"));

    Tree f = parse_ok("cylinder(h = 2, d1 = 3, r = 1);");  // d1 -> r1 = 1.5, r2 = 1
    EXPECT_EQ(f.primitives.at(0).cone_r0, 1.0);
    EXPECT_NEAR(f.primitives[0].cone_r1, 1 / 1.5, 1e-15);
}

TEST(CsgReader, DegenerateSizesAreEmptyAsInOpenScad) {
    // Verified with openscad 2021.01: each of these alone renders nothing.
    for (const char* text : {"cube(size = [0, 1, 1]);", "cube(size = [1, -1, 1]);", "cube(-1);",
                             "cube(size = [inf, 1, 1]);", "sphere(r = 0);", "sphere(r = -1);", "sphere(r = -nan);",
                             "cylinder(h = 0, r1 = 1, r2 = 1);", "cylinder(h = -1, r1 = 1, r2 = 1);",
                             "cylinder(h = 1, r1 = 0, r2 = 0);", "cylinder(h = 1, r1 = -1, r2 = 1);",
                             "cylinder(h = inf, r = 1);"}) {
        Diagnostics w;
        Tree t = parse_ok(text, &w);
        EXPECT_TRUE(t.empty()) << text;
        EXPECT_TRUE(has_warning(w, "in.csg:1:1:")) << text;
    }
    // One zero radius is a cone (verified: cylinder(h=1, r1=0, r2=1) renders).
    Tree cone = parse_ok("cylinder(h = 1, r1 = 0, r2 = 1);");
    EXPECT_EQ(only_primitive(cone).cone_r0, 0.0);
}

TEST(CsgReader, MultmatrixComposesWithParents) {
    const char* text =
        "multmatrix([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]) {\n"
        "\tmultmatrix([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]) {\n"
        "\t\tcube(size = [1, 2, 3], center = false);\n"
        "\t}\n"
        "}\n";
    Tree t = parse_ok(text);
    const Primitive& p = only_primitive(t);
    Affine want = rows({{{1, 0, 0, 1}, {0, 1, 0, 2}, {0, 0, 1, 3}}}) *
                  rows({{{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 2, 0}}}) * Affine::scaling({1, 2, 3});
    expect_affine(p.transform, want);
    Vec3 corner = p.transform.point({1, 1, 1});  // cube corner (1,2,3) -> rotate -> scale z -> move
    EXPECT_NEAR(corner.x, -1, 1e-12);
    EXPECT_NEAR(corner.y, 3, 1e-12);
    EXPECT_NEAR(corner.z, 9, 1e-12);
    EXPECT_EQ(p.where.to_string(), "in.csg:3:3");
    // The transform does not leak to siblings after the block closes.
    Tree s = parse_ok(std::string(text) + "sphere(r = 1);");
    expect_affine(s.primitives.at(1).transform, Affine{});
}

TEST(CsgReader, MultmatrixAsOpenScadBuildsIt) {
    // Verified: [..., [0,0,0,2]] is divided by 2 (a cube of 0.5); the projective part of the last
    // row is dropped by OpenSCAD's renderer; missing rows stay the identity's.
    Tree a = parse_ok("multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 2]]) cube();");
    expect_affine(only_primitive(a).transform, Affine::scaling({0.5, 0.5, 0.5}));
    Diagnostics w;
    Tree b = parse_ok("multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 1, 1, 2]]) cube();", &w);
    expect_affine(only_primitive(b).transform, Affine::scaling({0.5, 0.5, 0.5}));
    EXPECT_TRUE(has_warning(w, "in.csg:1:1: ignoring the projective part"));
    Tree c = parse_ok("multmatrix([[2, 0, 0, 5], [0, 1, 0, 0]]) cube();");
    expect_affine(only_primitive(c).transform, rows({{{2, 0, 0, 5}, {0, 1, 0, 0}, {0, 0, 1, 0}}}));
}

TEST(CsgReader, MultmatrixNonFiniteIsALocatedError) {
    EXPECT_EQ(error_of("multmatrix([[1, 0, 0, inf], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n\tcube();\n}"),
              "in.csg:1:23: multmatrix entry is not finite");
    EXPECT_EQ(error_of("union() {\n  multmatrix([[1, 0, 0, 0], [0, -nan, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube();\n}"),
              "in.csg:2:33: multmatrix entry is not finite");
    EXPECT_EQ(error_of("multmatrix([[1, 0, 0, 1e999], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube();"),
              "in.csg:1:23: multmatrix entry is not finite");
    EXPECT_EQ(error_of("multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 0]]) cube();"),
              "in.csg:1:1: multmatrix is not finite after dividing by m[3][3] = 0");
}

TEST(CsgReader, SingularMultmatrixEmptiesItsSubtreeWithAWarning) {
    const char* singular = "multmatrix([[0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { cube(); }";
    Diagnostics w;
    Tree t = parse_ok(singular, &w);
    EXPECT_TRUE(t.empty());
    EXPECT_TRUE(has_warning(w, "in.csg:1:1: multmatrix is singular"));
    // Verified: it still counts as a child (empties a difference whose first child it is).
    EXPECT_EQ(shape_of(std::string("difference() { ") + singular + " cube(2); }"), "empty");
    EXPECT_EQ(shape_of(std::string("union() { ") + singular + " sphere(); }"), "S1");
    // Products that underflow to singular are caught as well.
    EXPECT_EQ(shape_of("multmatrix([[1e-200, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])"
                       " multmatrix([[1e-200, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube();"),
              "empty");
}

// ---------------------------------------------------------------- colours

TEST(CsgReader, ColorOfTheEnclosingColorNode) {
    Tree t = parse_ok("color([1, 0, 0, 0.5]) {\n\tsphere(r = 1);\n}\ncube();");
    ASSERT_EQ(t.primitives.size(), 2u);
    const Primitive& s = t.primitives[0];
    EXPECT_TRUE(s.has_color);
    EXPECT_FLOAT_EQ(s.color.r, 1);
    EXPECT_FLOAT_EQ(s.color.g, 0);
    EXPECT_FLOAT_EQ(s.color.b, 0);
    EXPECT_FLOAT_EQ(s.color.a, 0.5);
    EXPECT_FALSE(t.primitives[1].has_color);

    Tree named = parse_ok("color(c = [0, 1, 0], alpha = 0.25) cube();");
    EXPECT_TRUE(only_primitive(named).has_color);
    EXPECT_FLOAT_EQ(named.primitives[0].color.g, 1);
    EXPECT_FLOAT_EQ(named.primitives[0].color.a, 0.25);

    Tree hex = parse_ok("color(\"#0000ff80\") cube();");
    EXPECT_FLOAT_EQ(only_primitive(hex).color.b, 1);
    EXPECT_NEAR(hex.primitives[0].color.a, 128 / 255.f, 1e-6);

    // Names as openscad 2021.01 resolves them (case-insensitive).
    Tree name = parse_ok("color(\"SteelBlue\", 0.5) cube();");
    EXPECT_NEAR(only_primitive(name).color.r, 70 / 255.f, 1e-6);
    EXPECT_NEAR(name.primitives[0].color.g, 130 / 255.f, 1e-6);
    EXPECT_NEAR(name.primitives[0].color.b, 180 / 255.f, 1e-6);
    EXPECT_FLOAT_EQ(name.primitives[0].color.a, 0.5);
    Tree gray = parse_ok("color(\"gray\") cube();");  // CSS grey, not X11's
    EXPECT_NEAR(only_primitive(gray).color.r, 128 / 255.f, 1e-6);
    Tree clear = parse_ok("color(\"transparent\") cube();");
    EXPECT_FLOAT_EQ(only_primitive(clear).color.a, 0);
    Diagnostics w;
    Tree unknown = parse_ok("color(\"notacolour\") cube();", &w);
    EXPECT_FALSE(only_primitive(unknown).has_color);
    EXPECT_TRUE(has_warning(w, "in.csg:1:7: ignoring unknown colour \"notacolour\""));
    Diagnostics w2;
    Tree bright = parse_ok("color([2, 0.5, 0]) cube();", &w2);
    EXPECT_FLOAT_EQ(only_primitive(bright).color.r, 1);
    EXPECT_FLOAT_EQ(bright.primitives[0].color.g, 0.5);
    EXPECT_FLOAT_EQ(bright.primitives[0].color.a, 1);  // a missing channel is 1
    EXPECT_TRUE(has_warning(w2, "clamped"));
}

TEST(CsgReader, OutermostValidColorWinsAsInOpenScad) {
    // Verified with openscad 2021.01 preview images (see csg_reader.cpp): the outer colour wins.
    Tree a = parse_ok("color([1, 0, 0, 1]) { color([0, 0, 1, 1]) { cube(); } }");
    EXPECT_FLOAT_EQ(only_primitive(a).color.r, 1);
    EXPECT_FLOAT_EQ(a.primitives[0].color.b, 0);
    // An alpha-only colour is not valid (channels -1), so the inner one applies.
    Tree b = parse_ok("color([-1, -1, -1, 0.3]) { color([0, 0, 1, 1]) { cube(); } }");
    EXPECT_FLOAT_EQ(only_primitive(b).color.b, 1);
    EXPECT_FLOAT_EQ(b.primitives[0].color.a, 1);
    Tree c = parse_ok("color([0, 1, 0, 1]) { color([-1, -1, -1, 0.3]) { cube(); } }");
    EXPECT_FLOAT_EQ(only_primitive(c).color.g, 1);
    EXPECT_FLOAT_EQ(c.primitives[0].color.a, 1);
    Tree d = parse_ok("color([-1, -1, -1, 0.3]) { cube(); }");
    EXPECT_FALSE(only_primitive(d).has_color);
}

TEST(CsgReader, RenderIsATransparentGroupThatDropsInnerColors) {
    Tree a = parse_ok("render(convexity = 2) { color([0, 0, 1, 1]) { cube(); } sphere(); }");
    EXPECT_EQ(shape(a, a.root), "U(B0,S1)");
    EXPECT_FALSE(a.primitives.at(0).has_color);  // verified: default yellow in OpenSCAD's preview
    Tree b = parse_ok("color([1, 0, 0, 1]) render(convexity = 1) { color([0, 0, 1, 1]) { cube(); } }");
    EXPECT_FLOAT_EQ(only_primitive(b).color.r, 1);
    EXPECT_FLOAT_EQ(b.primitives[0].color.b, 0);
}

// ---------------------------------------------------------------- structure

TEST(CsgReader, OperationsStayNary) {
    EXPECT_EQ(shape_of("union() { cube(); sphere(); cylinder(); }"), "U(B0,S1,C2)");
    EXPECT_EQ(shape_of("difference() { cube(); sphere(); cylinder(); cube(); }"), "D(B0,S1,C2,B3)");
    EXPECT_EQ(shape_of("intersection() { cube(); sphere(); cylinder(); }"), "I(B0,S1,C2)");
    EXPECT_EQ(shape_of("cube(); sphere();"), "U(B0,S1)");  // the file is an implicit group
    // One-child operations and groups pass their child through.
    EXPECT_EQ(shape_of("group() { union() { difference() { intersection() { cube(); } } } }"), "B0");
    EXPECT_EQ(shape_of("difference() { union() { cube(); sphere(); } group() { cylinder(); cube(); } }"),
              "D(U(B0,S1),U(C2,B3))");
}

TEST(CsgReader, EmptyChildrenFollowOpenScad) {
    // Each case run through `openscad -o out.stl in.csg` (2021.01); see the table in csg_reader.cpp.
    EXPECT_EQ(shape_of("difference() { cube(size = [0, 1, 1]); cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { group(); cube(2); cube(size = [1, 1, 3]); }"), "empty");
    EXPECT_EQ(shape_of("difference() { union(); cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { union() { cube(size = [0, 1, 1]); } cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { group() { group(); } cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { group() { %cube(3); } cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { group() { *cube(3); } cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { render(convexity = 1) {} cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { color([1, 0, 0, 1]) {} cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { intersection() {} cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { difference() {} cube(2); }"), "empty");
    EXPECT_EQ(shape_of("difference() { multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {} cube(2); }"),
              "empty");
    EXPECT_EQ(shape_of("difference() { cube(2); group(); }"), "B0");
    EXPECT_EQ(shape_of("difference() { cube(2); group(); sphere(); cube(0); }"), "D(B0,S1)");
    EXPECT_EQ(shape_of("intersection() { cube(2); cube(size = [0, 1, 1]); }"), "empty");
    EXPECT_EQ(shape_of("intersection() { cube(2); group(); }"), "empty");
    EXPECT_EQ(shape_of("intersection() { group(); }"), "empty");
    EXPECT_EQ(shape_of("difference() { group(); }"), "empty");
    EXPECT_EQ(shape_of("union() { group(); cube(2); cube(size = [0, 1, 1]); }"), "B0");
    EXPECT_EQ(shape_of("group(); cube(2);"), "B0");
    EXPECT_EQ(shape_of(""), "empty");
    EXPECT_EQ(shape_of("group();"), "empty");
    // A whole emptied intersection leaves nothing behind in the tree.
    EXPECT_EQ(shape_of("union() { intersection() { cube(); sphere(); cube(0); } cylinder(); }"), "C3");
}

TEST(CsgReader, ModifiersFollowOpenScad) {
    // `*` and `%` children are not children at all (verified: neither is difference's first).
    EXPECT_EQ(shape_of("difference() { %cube(3); cube(2); cube(size = [1, 1, 3]); }"), "D(B1,B2)");
    EXPECT_EQ(shape_of("difference() { *cube(3); cube(2); cube(size = [1, 1, 3]); }"), "D(B1,B2)");
    EXPECT_EQ(shape_of("difference() { cube(2); %cube(size = [1, 1, 3]); }"), "B0");
    EXPECT_EQ(shape_of("intersection() { cube(2); %cube(1); }"), "B0");
    EXPECT_EQ(shape_of("%cube(1); cube(2);"), "B1");
    EXPECT_EQ(shape_of("%#cube(2);"), "empty");
    EXPECT_EQ(shape_of("#cube(2);"), "B0");
    // Nothing inside a skipped subtree is checked: OpenSCAD never makes it geometry.
    // (Ids count every statement that could be geometry, skipped or not: 4 before the sphere.)
    EXPECT_EQ(shape_of("*hull() { cube(); } %linear_extrude(height = 1) square(); sphere();"), "S4");
    // `!`: the first root in file order, outside `*`, is the whole model, without its
    // ancestors' transforms and its own `%`.
    EXPECT_EQ(shape_of("cube(3); !cube(1);"), "B1");
    EXPECT_EQ(shape_of("difference() { cube(2); !sphere(); }"), "S1");
    EXPECT_EQ(shape_of("*union() { !cube(1); } cube(2);"), "B1");
    EXPECT_EQ(shape_of("%union() { !cube(1); } cube(2);"), "B0");
    EXPECT_EQ(shape_of("!%cube(1); cube(2);"), "B0");
    EXPECT_EQ(shape_of("!union() { %cube(1); } cube(2);"), "empty");
    EXPECT_EQ(shape_of("*!cube(2); cube(1);"), "B1");
    EXPECT_EQ(shape_of("!union() { !cube(1); cube(2); }"), "U(B0,B1)");
    Diagnostics w;
    Tree t = parse_ok("!cube(1);\n!cube(2);", &w);
    EXPECT_EQ(shape(t, t.root), "B0");
    EXPECT_TRUE(has_warning(w, "in.csg:2:2: more than one root modifier (!); using the one at 1:2"));
    Tree moved = parse_ok("color([1, 0, 0, 1]) multmatrix([[1, 0, 0, 10], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n !cube(1);\n}");
    expect_affine(only_primitive(moved).transform, Affine{});
    EXPECT_FALSE(moved.primitives[0].has_color);
    // Statements outside the root still count for input_index, and are not checked.
    EXPECT_EQ(shape_of("hull() { cube(); } sphere(); !cylinder();"), "C3");
}

TEST(CsgReader, InputIndexCountsEveryPrimitiveStatement) {
    const char* text =
        "cube(size = [1, 1, 1], center = false);\n"         // 0
        "*sphere(r = 1);\n"                                 // 1: disabled
        "%cylinder(h = 1, r1 = 1, r2 = 1, center = false);\n"  // 2: background
        "cube(size = [0, 1, 1], center = false);\n"         // 3: empty
        "group() {\n"
        "  *group() { cube(); polyhedron(points = [], faces = []); }\n"  // 4, 5
        "  sphere(r = 2);\n"                                // 6
        "}\n"
        "cube() { sphere(); }\n"                            // 7, and 8 ignored
        "cylinder();\n";                                    // 9
    Diagnostics w;
    Tree t = parse_ok(text, &w);
    expect_valid(t);
    ASSERT_EQ(t.primitives.size(), 4u);
    EXPECT_EQ(shape(t, t.root), "U(B0,S6,B7,C9)");
    EXPECT_EQ(t.primitives[1].where.to_string(), "in.csg:7:3");
    EXPECT_EQ(t.primitives[3].where.to_string(), "in.csg:10:1");
    EXPECT_TRUE(has_warning(w, "in.csg:9:1: ignoring the children of 'cube'"));
}

TEST(CsgReader, SyntaxVariantsOfHandWrittenFiles) {
    // Comments, a child without braces, bare blocks, empty statements, trailing commas.
    const char* text =
        "// a comment\n"
        "/* a block\n comment */ union() {\n"
        "  multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1],]) sphere(r = 1);;\n"
        "  { cube(size = [1, 2, 3,], ); }\n"
        "}\n";
    Tree t = parse_ok(text);
    expect_valid(t);
    EXPECT_EQ(shape(t, t.root), "U(S0,B1)");
    expect_affine(t.primitives[0].transform, Affine::translation({1, 0, 0}));
    EXPECT_EQ(t.primitives[1].where.to_string(), "in.csg:5:5");
    Diagnostics w;
    Tree a = parse_ok("$fn = 32;\ncube();", &w);
    EXPECT_EQ(a.primitives.size(), 1u);
    EXPECT_TRUE(has_warning(w, "in.csg:1:1: ignoring assignment to '$fn'"));
    Diagnostics w2;
    parse_ok("cube(size = 1, colour = 2);", &w2);
    EXPECT_TRUE(has_warning(w2, "in.csg:1:16: ignoring unknown parameter 'colour' of 'cube'"));
}

TEST(CsgReader, RealOpenScadExportParses) {
    // Written by openscad 2021.01 from a .scad with translate/rotate/color/difference/modifiers.
    const char* text =
        "color([1, 0, 0, 0.5]) {\n"
        "\tmultmatrix([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]) {\n"
        "\t\tmultmatrix([[0.813798, -0.44097, 0.378522, 0], [0.469846, 0.882564, 0.0180283, 0], "
        "[-0.34202, 0.163176, 0.925417, 0], [0, 0, 0, 1]]) {\n"
        "\t\t\tcube(size = [1, 2, 3], center = true);\n"
        "\t\t}\n"
        "\t}\n"
        "}\n"
        "cylinder($fn = 0, $fa = 12, $fs = 2, h = 3, r1 = 1, r2 = 0, center = true);\n"
        "render(convexity = 2) {\n"
        "\tdifference() {\n"
        "\t\tcube(size = [1, 1, 1], center = false);\n"
        "%\t\tcube(size = [3, 3, 3], center = false);\n"
        "#\t\tsphere($fn = 0, $fa = 12, $fs = 2, r = 0.5);\n"
        "\t}\n"
        "}\n"
        "multmatrix([[1, 0, 0, 0], [0, 2, 0, 0], [0, 0, 3, 0], [0, 0, 0, 1]]) {\n"
        "\tpolyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], "
        "[0, 2, 3], [1, 3, 2]], convexity = 1);\n"
        "}\n"
        "cube(size = [1e-05, 1e-05, 1e-05], center = false);\n";
    Diagnostics w;
    Tree t = parse_ok(text, &w);
    expect_valid(t);
    EXPECT_EQ(shape(t, t.root), "U(B0,C1,D(B2,S4),P5,B6)");
    EXPECT_TRUE(t.primitives[0].has_color);
    EXPECT_EQ(t.primitives[3].where.to_string(), "in.csg:13:4");
    EXPECT_NEAR(t.primitives[5].transform.m[0][0], 1e-5, 1e-20);
    EXPECT_EQ(t.primitives[4].kind, PrimitiveKind::ConvexPolyhedron);
    EXPECT_EQ(t.primitives[4].transform.m[1][1], 2);
    EXPECT_TRUE(w.empty()) << w[0].to_string();
}

// ---------------------------------------------------------------- polyhedra

TEST(CsgReader, ConvexPolyhedronInEitherWinding) {
    for (bool reverse : {false, true}) {
        SCOPED_TRACE(reverse ? "counter-clockwise faces" : "OpenSCAD's clockwise faces");
        std::string text = std::string("polyhedron(points = ") + kCubePoints + ", faces = " +
                           (reverse ? reversed_faces(kCubeFaces) : faces_text(kCubeFaces)) + ", convexity = 1);";
        Tree t = parse_ok(text);
        const Primitive& p = only_primitive(t);
        ASSERT_EQ(p.kind, PrimitiveKind::ConvexPolyhedron);
        ASSERT_LT(p.shape, t.polyhedra.size());
        const ConvexPolyhedron& c = t.polyhedra[p.shape];
        EXPECT_EQ(c.planes.size(), 6u);
        EXPECT_EQ(c.vertices.size(), 8u);
        for (const Plane& pl : c.planes) {
            EXPECT_NEAR(length(pl.normal), 1, 1e-12);
            EXPECT_LT(dot(pl.normal, Vec3{5, 3.5, 2.5}), pl.offset);  // outward: the centre is inside
            for (const Vec3& v : c.vertices) EXPECT_LE(dot(pl.normal, v), pl.offset + 1e-9);
        }
        expect_affine(p.transform, Affine{});
    }
}

TEST(CsgReader, CoplanarTrianglesMergeIntoOnePlane) {
    // The cube with every quad split into two triangles: 12 faces, 6 planes.
    std::vector<std::vector<int>> tris;
    for (const auto& q : kCubeFaces) {
        tris.push_back({q[0], q[1], q[2]});
        tris.push_back({q[0], q[2], q[3]});
    }
    Tree t = parse_ok(std::string("polyhedron(points = ") + kCubePoints + ", faces = " + faces_text(tris) + ");");
    ASSERT_EQ(only_primitive(t).kind, PrimitiveKind::ConvexPolyhedron);
    EXPECT_EQ(t.polyhedra.at(0).planes.size(), 6u);
}

TEST(CsgReader, ExportedConvexPolyhedronWithRoundedPointsStaysConvex) {
    // An icosahedron as openscad writes it: 6 significant digits, so the points are slightly off.
    const double g = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vec3> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                           {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    std::vector<std::vector<int>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                       {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    std::string pts = "[";
    char buf[128];
    for (size_t i = 0; i < v.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%s[%g, %g, %g]", i ? ", " : "", v[i].x * 3.7, v[i].y * 3.7, v[i].z * 3.7);
        pts += buf;
    }
    pts += "]";
    Tree t = parse_ok("polyhedron(points = " + pts + ", faces = " + faces_text(f) + ");");
    ASSERT_EQ(only_primitive(t).kind, PrimitiveKind::ConvexPolyhedron);
    EXPECT_EQ(t.polyhedra.at(0).planes.size(), 20u);
}

TEST(CsgReader, ConcavePolyhedronIsAnOutwardMeshInEitherWinding) {
    for (bool reverse : {false, true}) {
        SCOPED_TRACE(reverse ? "clockwise faces" : "counter-clockwise faces");
        std::string text = std::string("polyhedron(points = ") + kLPoints +
                           ", faces = " + (reverse ? reversed_faces(kLFaces) : faces_text(kLFaces)) + ");";
        Diagnostics w;
        Tree t = parse_ok(text, &w);
        const Primitive& p = only_primitive(t);
        ASSERT_EQ(p.kind, PrimitiveKind::Mesh);
        const TriangleMesh& m = t.meshes.at(p.shape);
        EXPECT_EQ(m.vertices.size(), 12u);
        EXPECT_EQ(m.triangles.size(), 2u * 4 + 6u * 2);  // fan-triangulated 6-gons and quads
        EXPECT_NEAR(mesh_volume(m), 3.0, 1e-12);        // positive: counter-clockwise from outside
        EXPECT_TRUE(w.empty());
    }
}

TEST(CsgReader, PolyhedronUnderATransformAndLegacyTriangles) {
    Tree t = parse_ok(
        "multmatrix([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
        "  polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], triangles = [[0, 1, 2], [0, 3, 1], "
        "[0, 2, 3], [1, 3, 2]]);\n}");
    const Primitive& p = only_primitive(t);
    EXPECT_EQ(p.kind, PrimitiveKind::ConvexPolyhedron);
    EXPECT_EQ(p.where.to_string(), "in.csg:2:3");
    expect_affine(p.transform, Affine::scaling({-1, 1, 1}));
    EXPECT_EQ(t.polyhedra.at(0).planes.size(), 4u);
}

// NopSCADlib's box clips with a polyhedron slab of 54 x 37.4 x 2e10 (tests/corpus/scad: box.scad):
// a solid whose volume is far below its diagonal cubed is still a solid.
TEST(CsgReader, ThinSlabPolyhedronIsKept) {
    Diagnostics w;
    Tree slab = parse_ok("polyhedron(points = [[0, 0, -1e10], [54, 0, -1e10], [54, 37.4, -1e10], [0, 37.4, -1e10], "
                         "[0, 0, 1e10], [54, 0, 1e10], [54, 37.4, 1e10], [0, 37.4, 1e10]], "
                         "faces = [[0, 1, 2, 3], [5, 4, 7, 6], [0, 4, 5, 1], [1, 5, 6, 2], [2, 6, 7, 3], [3, 7, 4, 0]]);", &w);
    ASSERT_FALSE(slab.empty());
    EXPECT_FALSE(has_warning(w, "encloses no volume"));
    EXPECT_EQ(only_primitive(slab).kind, PrimitiveKind::ConvexPolyhedron);
}

TEST(CsgReader, OpenOrFlatPolyhedraWarn) {
    Diagnostics w;
    Tree open = parse_ok("polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3]]);", &w);
    EXPECT_EQ(only_primitive(open).kind, PrimitiveKind::Mesh);
    EXPECT_TRUE(has_warning(w, "in.csg:1:1: polyhedron is not closed (3 edge(s) used once"));

    Diagnostics w2;
    Tree flat = parse_ok("polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces = [[0, 1, 2], [2, 1, 0]]);", &w2);
    EXPECT_TRUE(flat.empty());
    EXPECT_TRUE(has_warning(w2, "encloses no volume"));

    // Flat but tilted, far from the origin: still no volume.
    Diagnostics w2b;
    Tree tilted = parse_ok("polyhedron(points = [[1000, 0, 0], [1003, 1, 2], [1000, 5, 1], [1006, 7, 5]], "
                           "faces = [[0, 1, 2], [2, 1, 3], [0, 2, 3], [1, 0, 3]]);", &w2b);
    EXPECT_TRUE(tilted.empty());
    EXPECT_TRUE(has_warning(w2b, "encloses no volume"));

    Diagnostics w3;
    Tree none = parse_ok("polyhedron(points = [], faces = []);", &w3);
    EXPECT_TRUE(none.empty());
    EXPECT_TRUE(has_warning(w3, "no faces"));

    Diagnostics w4;  // one face flipped against the rest
    Tree bad = parse_ok("polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 2, 3]]);", &w4);
    EXPECT_EQ(only_primitive(bad).kind, PrimitiveKind::Mesh);
    EXPECT_TRUE(has_warning(w4, "not consistently oriented"));
}

TEST(CsgReader, PolyhedronErrorsAreLocated) {
    EXPECT_EQ(error_of("polyhedron(points = [[0, 0, 0], [nan, 0, 0], [0, 1, 0]], faces = [[0, 1, 2]]);"),
              "in.csg:1:33: polyhedron point 1 is not finite");
    EXPECT_EQ(error_of("polyhedron(points = [[0, 0, 0], [1, 0], [0, 1, 0]], faces = [[0, 1, 2]]);"),
              "in.csg:1:33: polyhedron point 1 is not a vector of 3 numbers");
    EXPECT_EQ(error_of("polyhedron(faces = [[0, 1, 2]]);"),
              "in.csg:1:1: polyhedron points must be a vector of [x, y, z] points");
    EXPECT_EQ(error_of("polyhedron(points = [[0, 0, 0]], faces = 3);"),
              "in.csg:1:42: polyhedron faces must be a vector of faces");
}

// OpenSCAD 2021.01 drops a bad index from its face and a face left with fewer than 3 points, with
// a warning, and goes on: `openscad -o x.stl` of this polyhedron writes exactly the first three
// faces (an open surface) after "Point index 9 is out of bounds (from faces[3][2])".
TEST(CsgReader, MalformedPolyhedronFacesAreDroppedWithAWarning) {
    Diagnostics w;
    Tree t = parse_ok("polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],\n"
                      "  faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 9], [1, 2], 7, [0, 1.5, 2, inf]]);",
                      &w);
    const Primitive& p = only_primitive(t);
    ASSERT_EQ(p.kind, PrimitiveKind::Mesh);
    EXPECT_EQ(t.meshes.at(p.shape).triangles.size(), 3u);
    EXPECT_TRUE(has_warning(w, "in.csg:2:52: point index 9 is out of bounds (0 to 4) (from faces[3][2])"));
    EXPECT_TRUE(has_warning(w, "in.csg:2:64: polyhedron face 5 is not a vector of point indices; dropped"));
    EXPECT_TRUE(has_warning(w, "in.csg:2:71: point index is not an integer (from faces[6][1])"));
    EXPECT_TRUE(has_warning(w, "4 polyhedron face(s) with fewer than 3 valid points dropped"));
    EXPECT_TRUE(has_warning(w, "not closed"));

    Diagnostics none;
    EXPECT_TRUE(parse_ok("polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces = [[0, 1, 7]]);", &none).empty());
    EXPECT_TRUE(has_warning(none, "no valid faces"));
}

// ---------------------------------------------------------------- errors

// With subtree evaluation off (CsgReadOptions::evaluate_subtrees), every node that is not plain CSG
// is an error naming it.
TEST(CsgReader, UnsupportedNodesNameThemselves) {
    CsgReadOptions o;
    o.evaluate_subtrees = false;
    auto error_of = [&](const std::string& text) { return ::error_of(text, o); };
    EXPECT_EQ(error_of("hull() {\n\tcube(size = [1, 1, 1], center = false);\n}\n"), "in.csg:1:1: 'hull' is not supported yet");
    EXPECT_EQ(error_of("union() {\n  linear_extrude(height = 1, center = false) {\n    square(size = [1, 1]);\n  }\n}"),
              "in.csg:2:3: 'linear_extrude' is not supported yet");
    EXPECT_EQ(error_of("cube();\nsquare(size = [1, 1], center = false);"), "in.csg:2:1: 'square' is not supported yet");
    // rotate_extrude() alone is not a torus (torus_pattern.h), so it is refused with its own message.
    EXPECT_EQ(error_of("group() { rotate_extrude(); }"),
              "in.csg:1:11: 'rotate_extrude' is supported only as a torus (one circle, off the axis by at least its "
              "radius, swept a full turn) unless openscad evaluates it");
    for (const char* name : {"minkowski", "import", "surface", "projection", "offset", "text",
                             "circle", "polygon", "resize", "translate", "frobnicate"}) {
        EXPECT_EQ(error_of(std::string("group() { ") + name + "(); }"),
                  std::string("in.csg:1:11: '") + name + "' is not supported yet");
    }
}

TEST(CsgReader, SyntaxErrorsAreLocated) {
    EXPECT_EQ(error_of("cube(size = [1, 2, 3]"), "in.csg:1:22: expected ',' or ')' in the arguments of 'cube', found end of input");
    EXPECT_EQ(error_of("union() {\n  cube();\n"), "in.csg:3:1: unexpected end of input: 'union' at 1:1 is not closed with '}'");
    EXPECT_EQ(error_of("cube();\n}"), "in.csg:2:1: unexpected '}' without a matching '{'");
    EXPECT_EQ(error_of("union() { multmatrix([[1, 0, 0, 0]]) }"),
              "in.csg:1:38: 'multmatrix' at 1:11 needs ';' or a child statement, found '}'");
    EXPECT_EQ(error_of("text(text = \"abc);"), "in.csg:1:13: unterminated string");
    EXPECT_EQ(error_of("cube();\n  /* never closed"), "in.csg:2:3: unterminated /* comment");
    EXPECT_EQ(error_of("cube(size = 2 @ 3);"), "in.csg:1:15: unexpected character '@'");
    EXPECT_EQ(error_of("cube(size = \x01);"), "in.csg:1:13: unexpected character byte 0x01");
    EXPECT_EQ(error_of("cube(size = x);"), "in.csg:1:13: unknown identifier 'x': variables and expressions are not supported");
    EXPECT_EQ(error_of("cube(size = 1 + 2);"), "in.csg:1:15: expected ',' or ')' in the arguments of 'cube', found '+'");
    EXPECT_EQ(error_of("cube(size = [1, 2 3]);"), "in.csg:1:19: expected ',' or ']' in a vector, found number 3");
    EXPECT_EQ(error_of("cube(size = -true);"), "in.csg:1:14: expected a number after the sign, found 'true'");
    EXPECT_EQ(error_of("cube;"), "in.csg:1:5: expected '(' after 'cube', found ';'");
    EXPECT_EQ(error_of("union() { 3; }"), "in.csg:1:11: expected a statement, found number 3");
    EXPECT_EQ(error_of("% = 3;"), "in.csg:1:3: expected a module name after the modifier, found '='");
    EXPECT_EQ(error_of("module m() { cube(); }"), "in.csg:1:8: expected '(' after 'module', found 'm'");
    EXPECT_EQ(error_of("cube(size = );"), "in.csg:1:13: expected a value, found ')'");
}

TEST(CsgReader, ValueDepthIsLimited) {
    auto nested = [](int depth) {
        return "cube(size = " + std::string(size_t(depth), '[') + "1" + std::string(size_t(depth), ']') + ");";
    };
    Tree t;
    Diagnostics w;
    EXPECT_TRUE(parse(nested(64), t, &w).ok);  // accepted (and ignored as a size)
    EXPECT_EQ(error_of(nested(65)), "in.csg:1:77: values nested deeper than 64 levels");
    CsgReadOptions shallow;
    shallow.max_value_depth = 2;
    EXPECT_EQ(error_of("cube(size = [[[1]]]);", shallow), "in.csg:1:15: values nested deeper than 2 levels");
    EXPECT_TRUE(parse("cube(size = [1, 2, 3]);", t, nullptr, shallow).ok);
    // Depth bound holds for a pathological input as well: no stack overflow.
    EXPECT_EQ(error_of("cube(size = " + std::string(1000000, '[')), "in.csg:1:77: values nested deeper than 64 levels");
}

TEST(CsgReader, HugeNumbersBehaveLikeStrtod) {
    Diagnostics w;
    Tree t = parse_ok("cube(size = [1e999, 1, 1]); cube(size = [1e-999, 1, 1]); cube(size = 0.000000000000000000001e-400);", &w);
    EXPECT_TRUE(t.empty());  // inf and 0 sizes: empty, as OpenSCAD would make them
    Tree big = parse_ok("sphere(r = 100000000000000000000000000000000000000000000000000000000000000000000);");
    EXPECT_NEAR(only_primitive(big).transform.m[0][0], 1e68, 1e55);
}

TEST(CsgReader, DeepNestingParsesWithoutRecursion) {
    const int depth = 100000;
    std::string text;
    text.reserve(size_t(depth) * 40);
    for (int i = 0; i < depth; ++i) text += "union() {\n";
    text += "cube();\n";
    for (int i = 0; i < depth; ++i) text += "}\n";
    Tree t = parse_ok(text);
    ASSERT_EQ(t.primitives.size(), 1u);
    EXPECT_EQ(t.primitives[0].where.to_string(), "in.csg:" + std::to_string(depth + 1) + ":1");
    EXPECT_EQ(t.nodes[t.root].kind, NodeKind::Leaf);

    // Every level with two children: a 100,000-deep chain of operations.
    std::string chain;
    for (int i = 0; i < depth; ++i) chain += i % 2 ? "difference() { cube();\n" : "union() { sphere();\n";
    chain += "cylinder();\n";
    for (int i = 0; i < depth; ++i) chain += "}";
    Tree c = parse_ok(chain);
    EXPECT_EQ(c.primitives.size(), size_t(depth) + 1);
    EXPECT_EQ(c.nodes.size(), 2 * size_t(depth) + 1);
    expect_valid(c);

    // Brace-less children nest just as deep.
    std::string braceless;
    for (int i = 0; i < depth; ++i) braceless += "multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])\n";
    braceless += "cube();";
    Tree b = parse_ok(braceless);
    EXPECT_NEAR(only_primitive(b).transform.m[0][3], depth, 1e-6);

    // Deep but unclosed: a clean error, not a crash.
    EXPECT_EQ(error_of(std::string(text, 0, size_t(depth) * 10)),
              "in.csg:" + std::to_string(depth + 1) + ":1: unexpected end of input: 'union' at " +
                  std::to_string(depth) + ":1 is not closed with '}'");
}

TEST(CsgReader, TruncatedInputNeverCrashes) {
    const std::string text =
        "color([1, 0, 0, 0.5]) {\n\tmultmatrix([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]) {\n"
        "\t\tcube(size = [1, 2, 3], center = true);\n\t}\n}\n/* c */ // d\n"
        "difference() {\n\tsphere($fn = 0, $fa = 12, $fs = 2, r = 1e-05);\n%\tcube(size = 2);\n"
        "\tpolyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);\n"
        "\ttext(text = \"a\\\"b\");\n}\n";
    size_t ok = 0, failed = 0;
    for (size_t n = 0; n <= text.size(); ++n) {
        Tree t;
        Diagnostics w;
        Status s = parse(text.substr(0, n), t, &w);
        if (s.ok) {
            ++ok;
            expect_valid(t);
        } else {
            ++failed;
            EXPECT_EQ(s.to_string().rfind("in.csg:", 0), 0u) << s.to_string();
            EXPECT_GT(s.where.line, 0);
            EXPECT_GT(s.where.column, 0);
        }
    }
    EXPECT_GT(ok, 1u);  // the empty prefix and the prefixes ending after a whole statement
    EXPECT_GT(failed, text.size() / 2);
    Tree whole;
    // The text() is 2D inside a 3D difference: ignored with a warning, as OpenSCAD does.
    EXPECT_EQ(parse(text, whole).to_string(), "ok");
}

TEST(CsgReader, RandomInputNeverCrashes) {
    std::mt19937_64 rng(12345);
    const std::vector<std::string> pieces = {"union()", "{", "}", "(", ")", "[", "]", ",", ";", "=", "-", "cube",
                                             "sphere", "r", "1", "0", "1e999", "inf", "nan", "\"s\"", "!", "%",
                                             "#", "*", "polyhedron", "points", "faces", "multmatrix", "/*", "*/",
                                             "//", "\n", " ", "true", "undef", "\\", "\x80", "color", "$fn"};
    for (int round = 0; round < 3000; ++round) {
        std::string text;
        int len = int(rng() % 60);
        for (int k = 0; k < len; ++k) {
            if (rng() % 10 == 0) text += char(rng() % 256);
            else text += pieces[rng() % pieces.size()];
        }
        Tree t;
        Diagnostics w;
        Status s = parse(text, t, &w);
        if (s.ok) expect_valid(t);
        else EXPECT_EQ(s.to_string().rfind("in.csg:", 0), 0u) << s.to_string();
    }
}

TEST(CsgReader, FileErrorsNameThePath) {
    Tree t;
    Status missing = read_csg_file("/nonexistent/dir/model.csg", t);
    EXPECT_EQ(missing.to_string(), "/nonexistent/dir/model.csg: cannot open: No such file or directory");

    std::filesystem::path dir = std::filesystem::temp_directory_path() / "csgray_csg_reader_test";
    std::filesystem::create_directories(dir);
    std::string path = (dir / "m.csg").string();
    {
        std::ofstream(path) << "multmatrix([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]) {\n  import(file = \"part.nef3\");\n}\n";
    }
    EXPECT_EQ(read_csg_file(path, t).to_string(),
              path + ":2:3: csgray cannot evaluate 'import' at 2:3 (import of .nef3) itself, and no openscad is set to "
                     "evaluate it");
    {
        std::ofstream(path) << "sphere(r = 2);\n";
    }
    ASSERT_TRUE(read_csg_file(path, t).ok);
    EXPECT_EQ(t.primitives.at(0).where.to_string(), path + ":1:1");
    CsgReadOptions tiny;
    tiny.limits.file_bytes = 10;
    // One limit, the options' Limits, for the file read and for text handed in directly.
    EXPECT_EQ(read_csg_file(path, t, nullptr, tiny).to_string(),
              path + ": 15 bytes of input exceed the limit of 10 (raise it with --max-file-bytes)");
    EXPECT_EQ(parse_csg("sphere(r = 2);", "x.csg", t, nullptr, tiny).to_string(),
              "x.csg: 14 bytes of input exceed the limit of 10 (raise it with --max-file-bytes)");
    EXPECT_EQ(read_csg_file(dir.string(), t).to_string().rfind(dir.string() + ": cannot read", 0), 0u);
    std::filesystem::remove_all(dir);
}
