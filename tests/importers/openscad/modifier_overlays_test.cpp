// `#` and `%` as the preview shows them: a `%` subtree is an overlay and never part of the
// model, a `#` one is both; with or without overlays asked for, the model itself is the same
// tree OpenSCAD 2021.01 evaluates (the rules checked in csg_reader_test against the real program).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/overlay_tree.h"
#include "importers/openscad/csg_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// "U(B0,D(S1,C2))": kind letters with the input_index of each leaf (as csg_reader_test writes it).
std::string shape(const Tree& t, uint32_t n) {
    const TreeNode& node = t.nodes[n];
    if (node.kind == NodeKind::Leaf) {
        const Primitive& p = t.primitives[node.primitive];
        const char* k = p.kind == PrimitiveKind::Box ? "B" : p.kind == PrimitiveKind::Sphere ? "S"
                        : p.kind == PrimitiveKind::Cone ? "C" : "P";
        return k + std::to_string(p.input_index);
    }
    std::string s = node.kind == NodeKind::Union ? "U(" : node.kind == NodeKind::Intersection ? "I(" : "D(";
    for (size_t i = 0; i < node.children.size(); ++i) s += (i ? "," : "") + shape(t, node.children[i]);
    return s + ")";
}
std::string shape(const Tree& t) { return t.empty() ? "empty" : shape(t, t.root); }

struct Parsed {
    Tree model;
    std::vector<OverlayTree> overlays;
};

Parsed parse(const std::string& text, bool with_overlays = true) {
    Parsed p;
    openscad::CsgReadOptions o;
    o.evaluate_subtrees = false;
    if (with_overlays) o.overlays = &p.overlays;
    Status st = openscad::parse_csg(text, "t.csg", p.model, nullptr, o);
    EXPECT_TRUE(st.ok) << st.to_string();
    return p;
}

std::string overlays_text(const Parsed& p) {
    std::string s;
    for (const OverlayTree& o : p.overlays) s += std::string(o.kind == OverlayKind::Highlight ? "#" : "%") + shape(o.tree) + " ";
    return s;
}

void expect_color(const Color& c, double r, double g, double b, double a) {
    EXPECT_NEAR(c.r * 255, r, 1e-3);
    EXPECT_NEAR(c.g * 255, g, 1e-3);
    EXPECT_NEAR(c.b * 255, b, 1e-3);
    EXPECT_NEAR(c.a * 255, a, 1e-3);
}

TEST(ModifierOverlays, BackgroundIsAnOverlayAndNoPartOfTheModel) {
    Parsed p = parse("%cube(1); cube(2);");
    EXPECT_EQ(shape(p.model), "B1");
    EXPECT_EQ(overlays_text(p), "%B0 ");
    // OpenSCAD 2021.01's BACKGROUND colour (Renderer.cc colormap), for a part without color().
    expect_color(p.overlays[0].tree.primitives[0].color, 180, 180, 180, 128);
    EXPECT_NEAR(p.overlays[0].tree.primitives[0].transform.m[0][0], 1, 1e-12);
}

TEST(ModifierOverlays, HighlightStaysInTheModelAndIsDrawnWholeBeside) {
    Parsed p = parse("difference() { cube(2); #union() { sphere(1); cube(3); } }");
    EXPECT_EQ(shape(p.model), "D(B0,U(S1,B2))");
    EXPECT_EQ(overlays_text(p), "#U(S1,B2) ");  // a tree of its own; ids stay the file's
    EXPECT_EQ(p.overlays[0].tree.primitives.size(), 2u);
    for (const Primitive& q : p.overlays[0].tree.primitives) expect_color(q.color, 255, 81, 81, 128);
}

TEST(ModifierOverlays, BackgroundKeepsItsOwnColorAndHighlightDoesNot) {
    Parsed p = parse("%color([0, 0, 1, 0.25]) cube(1); #color([0, 1, 0]) cube(2); cube(3);");
    ASSERT_EQ(p.overlays.size(), 2u);
    expect_color(p.overlays[0].tree.primitives[0].color, 0, 0, 255, 0.25 * 255);
    expect_color(p.overlays[1].tree.primitives[0].color, 255, 81, 81, 128);
    // The model's own `#` part keeps its colour.
    EXPECT_NEAR(p.model.primitives[0].color.g, 1, 1e-6);
}

TEST(ModifierOverlays, NestedAndRootedModifiers) {
    EXPECT_EQ(overlays_text(parse("%union() { cube(1); %sphere(1); } cube(2);")), "%S1 %B0 ");
    // Outside a `!` root nothing is built, overlays included; inside it they are.
    EXPECT_EQ(overlays_text(parse("%cube(1); !union() { cube(2); %sphere(1); }")), "%S2 ");
    // `*` wins over everything inside it.
    EXPECT_EQ(overlays_text(parse("*union() { %cube(1); #sphere(1); } cube(2);")), "");
    // An empty `#` part adds nothing to draw but still counts in its difference().
    Parsed p = parse("difference() { #cube([0, 1, 1]); cube(2); }");
    EXPECT_EQ(shape(p.model), "empty");
    EXPECT_EQ(overlays_text(p), "");
}

// Property: asking for overlays never changes the model (the same tree, node for node, as the
// reader that skips `%` and ignores `#` builds), over the modifier rules' corner cases.
TEST(ModifierOverlays, TheModelIsTheSameWithOrWithoutOverlays) {
    const std::vector<std::string> texts{
        "difference() { %cube(3); cube(2); cube(size = [1, 1, 3]); }",
        "difference() { cube(2); %cube(size = [1, 1, 3]); }",
        "intersection() { cube(2); %cube(1); }",
        "difference() { group() { %cube(3); } cube(2); }",
        "!%cube(1); cube(2);",
        "!union() { %cube(1); } cube(2);",
        "union() { #cube(1); multmatrix([[1,0,0,2],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) { %sphere(1); #cylinder(h=1, r1=1, r2=1); } }",
        "difference() { #multmatrix([[0,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) cube(1); cube(2); }",
        "#intersection() { cube(2); %sphere(1); #sphere(1.5); }",
    };
    for (const std::string& t : texts) {
        Parsed with = parse(t, true), without = parse(t, false);
        EXPECT_EQ(test::to_csg_text(with.model), test::to_csg_text(without.model)) << t;
        EXPECT_EQ(shape(with.model), shape(without.model)) << t;
    }
}

}  // namespace
}  // namespace csgray
