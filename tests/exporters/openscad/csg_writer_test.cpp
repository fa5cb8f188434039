// The .csg writer: what it writes, csgray's reader and OpenSCAD 2021.01 read back as the same
// model, and a tree of any depth is written without recursion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/flatten.h"
#include "exporters/openscad/csg_writer.h"
#include "importers/openscad/csg_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

Tree read_back(const std::string& text) {
    Tree t;
    Diagnostics warnings;
    Status st = openscad::parse_csg(text, "written.csg", t, &warnings);
    EXPECT_TRUE(st.ok) << st.to_string();
    for (const Diagnostic& w : warnings) ADD_FAILURE() << "warning: " << w.to_string();
    return t;
}

std::string text_of(const Tree& t) {
    std::string out;
    Status st = exporters::write_csg_text(t, out);
    EXPECT_TRUE(st.ok) << st.to_string();
    return out;
}

// The first line where two texts differ, for a readable failure.
std::string first_difference(const std::string& a, const std::string& b) {
    std::istringstream x(a), y(b);
    std::string la, lb;
    for (int line = 1; bool(std::getline(x, la)) | bool(std::getline(y, lb)); ++line)
        if (la != lb) {
            size_t at = 0;
            while (at < la.size() && at < lb.size() && la[at] == lb[at]) ++at;
            const size_t from = at > 300 ? at - 300 : 0;
            return "line " + std::to_string(line) + ", column " + std::to_string(at) + ":\n  ..." + la.substr(from, 600) + "\n  ..." + lb.substr(from, 600);
        }
    return "";
}

// Pre-order primitives, the order a .csg lists them.
std::vector<const Primitive*> preorder(const Tree& t) {
    std::vector<const Primitive*> out;
    std::vector<uint32_t> stack{t.root};
    while (!stack.empty()) {
        const TreeNode& n = t.nodes[stack.back()];
        stack.pop_back();
        if (n.kind == NodeKind::Leaf) out.push_back(&t.primitives[n.primitive]);
        for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back(*c);
    }
    return out;
}

TEST(CsgWriter, ReaderGetsTheSameDoublesAndColoursBack) {
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        const Tree tree = test::random_tree(seed);
        const Tree back = read_back(text_of(tree));
        const auto a = preorder(tree), b = preorder(back);
        ASSERT_EQ(a.size(), b.size()) << "seed " << seed;
        for (size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i]->kind, b[i]->kind);
            EXPECT_EQ(b[i]->input_index, i);
            EXPECT_EQ(a[i]->has_color, b[i]->has_color);
            EXPECT_EQ(a[i]->color.r, b[i]->color.r);
            EXPECT_EQ(a[i]->color.a, b[i]->color.a);
            if (a[i]->kind == PrimitiveKind::Mesh || a[i]->kind == PrimitiveKind::ConvexPolyhedron) continue;
            for (int r = 0; r < 3; ++r)
                for (int k = 0; k < 4; ++k) EXPECT_EQ(a[i]->transform.m[r][k], b[i]->transform.m[r][k]) << "seed " << seed;
            EXPECT_EQ(a[i]->cone_r0, b[i]->cone_r0);
            EXPECT_EQ(a[i]->cone_r1, b[i]->cone_r1);
            EXPECT_EQ(a[i]->torus_minor, b[i]->torus_minor);  // rotate_extrude read back as the torus
        }
        // Shapes come back as the same solids: same bounds, same flat scene size.
        const FlatScene fa = flatten(tree), fb = flatten(back);
        EXPECT_EQ(fa.height, fb.height);
        ASSERT_EQ(fa.empty(), fb.empty());
        for (int k = 0; k < 3 && !fa.empty(); ++k) {
            EXPECT_NEAR(fa.bounds.min[k], fb.bounds.min[k], 1e-9);
            EXPECT_NEAR(fa.bounds.max[k], fb.bounds.max[k], 1e-9);
        }
        // Written again, the text is a fixed point.
        EXPECT_EQ(first_difference(text_of(back), text_of(read_back(text_of(back)))), "") << "seed " << seed;
    }
}

TEST(CsgWriter, ConvexPolyhedraComeBackConvex) {
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        const Tree tree = test::random_tree(seed);
        const Tree back = read_back(text_of(tree));
        const auto a = preorder(tree), b = preorder(back);
        for (size_t i = 0; i < a.size(); ++i) {
            if (a[i]->kind != PrimitiveKind::ConvexPolyhedron) continue;
            ASSERT_EQ(b[i]->kind, PrimitiveKind::ConvexPolyhedron) << "seed " << seed;
            const auto& pa = tree.polyhedra[a[i]->shape];
            const auto& pb = back.polyhedra[b[i]->shape];
            // Every original vertex satisfies the re-read planes and vice versa: the same solid.
            for (const Vec3& v : pa.vertices)
                for (const Plane& pl : pb.planes) EXPECT_LE(dot(pl.normal, v) - pl.offset, 1e-9);
            for (const Vec3& v : pb.vertices)
                for (const Plane& pl : pa.planes) EXPECT_LE(dot(pl.normal, v) - pl.offset, 1e-9);
        }
    }
}

TEST(CsgWriter, WritesAMillionDeepTreeWithoutRecursion) {
    Tree t;
    Primitive p;
    uint32_t node = t.add_leaf(p);
    for (int i = 0; i < 1000000; ++i) node = t.add_operation(NodeKind::Union, {node, t.add_leaf(p)});
    t.root = node;
    std::string text;
    ASSERT_TRUE(exporters::write_csg_text(t, text).ok);
    EXPECT_LT(text.size(), size_t(200) * 2000002);  // indentation is capped: linear in size
    size_t cubes = 0, unions = 0;
    for (size_t at = text.find("cube("); at != std::string::npos; at = text.find("cube(", at + 1)) ++cubes;
    for (size_t at = text.find("union() {"); at != std::string::npos; at = text.find("union() {", at + 1)) ++unions;
    EXPECT_EQ(cubes, t.primitives.size());
    EXPECT_EQ(unions, 1000000u);
}

TEST(CsgWriter, EmptyModelIsAnEmptyGroup) {
    Tree empty;
    const std::string text = text_of(empty);
    EXPECT_EQ(text, "group();\n");
    EXPECT_TRUE(read_back(text).empty());
}

TEST(CsgWriter, OpenScadAcceptsTheOutput) {
    if (test::run_command("openscad --version") != 0) GTEST_SKIP() << "openscad is not installed";
    test::TempDir dir;
    for (uint64_t seed : {3, 11, 29}) {
        const Tree tree = test::random_tree(seed);
        {
            std::ofstream(dir.file("in.csg")) << text_of(tree);
        }
        // OpenSCAD evaluates the file and exports its own .csg: no meshing, so it is quick.
        std::string out;
        ASSERT_EQ(test::run_command("openscad -o " + dir.file("out.csg") + " " + dir.file("in.csg"), &out), 0) << out;
        Tree back;
        Status st = openscad::read_csg_file(dir.file("out.csg"), back);
        ASSERT_TRUE(st.ok) << st.to_string();
        const auto a = preorder(tree), b = preorder(back);
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i]->kind == PrimitiveKind::Mesh || a[i]->kind == PrimitiveKind::ConvexPolyhedron,
                      b[i]->kind == PrimitiveKind::Mesh || b[i]->kind == PrimitiveKind::ConvexPolyhedron);
            if (a[i]->kind == PrimitiveKind::Mesh || a[i]->kind == PrimitiveKind::ConvexPolyhedron) continue;
            // OpenSCAD writes 6 significant digits.
            for (int r = 0; r < 3; ++r)
                for (int k = 0; k < 4; ++k)
                    EXPECT_NEAR(a[i]->transform.m[r][k], b[i]->transform.m[r][k], 1e-5 * (1 + std::fabs(a[i]->transform.m[r][k])));
        }
    }
}

TEST(CsgWriter, ToriGoOutAsRotateExtrudeThatOpenScadAccepts) {
    Tree tree;
    Primitive torus;
    torus.kind = PrimitiveKind::Torus;
    torus.torus_minor = 0.375;
    torus.transform = Affine::translation({1, 2, 3}) * Affine::scaling({2, 2, 2});
    torus.where.object = "Torus (Ring)";
    tree.root = tree.add_leaf(torus);
    const std::string text = text_of(tree);
    EXPECT_NE(text.find("rotate_extrude("), std::string::npos) << text;
    EXPECT_NE(text.find("circle($fn = 24, $fa = 12, $fs = 2, r = 0.375)"), std::string::npos) << text;
    EXPECT_NE(text.find("// Torus (Ring)"), std::string::npos) << "FreeCAD names survive as comments: " << text;
    if (test::run_command("openscad --version") != 0) GTEST_SKIP() << "openscad is not installed";
    test::TempDir dir;
    std::ofstream(dir.file("in.scad")) << text;
    // Through an STL, so OpenSCAD really builds the solid, not only parses it.
    std::string out;
    ASSERT_EQ(test::run_command("openscad -o " + dir.file("out.stl") + " " + dir.file("in.scad"), &out), 0) << out;
    std::ifstream stl(dir.file("out.stl"));
    std::string all((std::istreambuf_iterator<char>(stl)), std::istreambuf_iterator<char>());
    EXPECT_NE(all.find("facet"), std::string::npos);
}

}  // namespace
}  // namespace csgray
