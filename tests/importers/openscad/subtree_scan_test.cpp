// The first pass (scan_subtrees, arguments unread) must find the subtrees the builder's full
// parse hands to the evaluator: the same texts at the same places, nothing the builder reads
// itself. The builder is the reference here: it is the path that builds the tree.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/limits.h"
#include "core/tree.h"
#include "importers/openscad/csg_builder.h"
#include "importers/openscad/subtree_scan.h"

namespace csgray::openscad {
namespace {

struct Seen {
    std::string source;
    int line = 0, col = 0;
    bool operator==(const Seen&) const = default;
};

std::vector<Seen> builder_subtrees(const std::string& text, bool faceted) {
    std::vector<Seen> seen;
    const SubtreeEvaluator record = [&](std::string_view source, const SourceLocation& where, EvaluatedSubtree& r) {
        seen.push_back({std::string(source), where.line, where.column});
        r = EvaluatedSubtree{};
        return Status::success();
    };
    Diagnostics ignored;
    const std::string file = "m.csg";
    ReadContext diag{file, &ignored, Limits{}};
    Tree tree;
    EXPECT_TRUE(build_tree(text, 64, diag, tree, &record, faceted).ok);
    return seen;
}

std::vector<Seen> scanned_subtrees(const std::string& text, bool faceted, bool* has_3d = nullptr) {
    SubtreeScan scan;
    const Status st = scan_subtrees(text, "m.csg", 64, faceted, scan);
    EXPECT_TRUE(st.ok) << st.message;
    std::vector<Seen> seen;
    for (const PendingSubtree& p : scan.subtrees) seen.push_back({std::string(p.source), p.where.line, p.where.column});
    if (has_3d) *has_3d = scan.has_3d_primitives;
    return seen;
}

const char* const kModels[] = {
    // Nested subtrees: only the outermost is one.
    "union() {\n  hull() { cube(1); linear_extrude(height = 2) square(3); }\n  cube(2);\n}\n",
    // Strings and comments with parentheses and braces inside arguments.
    "linear_extrude(height = 1) text(text = \"a)(b}{\\\"c\", size = 3);\n"
    "/* ) */ multmatrix([[1,0,0,1],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) { offset(r = 1 /* ( */) square(2); }\n",
    // `*` and `%` are never part of the model; `#` is.
    "*hull() cube(1);\n%minkowski() { cube(1); sphere(1); }\n#resize([2,2,2]) cube(1);\n",
    // A torus pattern is the builder's own in the smooth fidelity, a subtree when faceted.
    "rotate_extrude($fn = 30) multmatrix([[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(r = 1);\n"
    "rotate_extrude(angle = 90) multmatrix([[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(r = 1);\n",
    // Brace-less chains, empty statements, bare blocks and a child-less subtree.
    "group() difference() { projection(cut = true) cube(3);; { surface(file = \"x.dat\"); } }\n"
    "import(file = \"a.stl\", layer = \"\", origin = [0, 0], scale = 1);\n",
};

TEST(SubtreeScan, FindsWhatTheBuilderEvaluates) {
    for (bool faceted : {false, true}) {
        for (const char* model : kModels) {
            SCOPED_TRACE(std::string(model) + (faceted ? " (faceted)" : " (smooth)"));
            EXPECT_EQ(scanned_subtrees(model, faceted), builder_subtrees(model, faceted));
        }
    }
}

TEST(SubtreeScan, TorusPatternIsNoSubtreeWhenSmooth) {
    const std::string model = kModels[3];
    EXPECT_EQ(scanned_subtrees(model, false).size(), 1u);  // only the quarter turn
    EXPECT_EQ(scanned_subtrees(model, true).size(), 2u);
}

TEST(SubtreeScan, ARootModifierIsLeftToTheBuilder) {
    // Only the builder knows what a `!` leaves out; the scan refuses rather than list too much.
    SubtreeScan scan;
    EXPECT_FALSE(scan_subtrees("!cube(1);\nminkowski() { cube(1); sphere(1); }\n", "m.csg", 64, false, scan).ok);
}

TEST(SubtreeScan, PrimitivesOutsideSubtreesMean3D) {
    bool has_3d = true;
    scanned_subtrees("linear_extrude(height = 1) square(1);\n*cube(1);\n", false, &has_3d);
    EXPECT_FALSE(has_3d);
    scanned_subtrees("linear_extrude(height = 1) square(1);\nmultmatrix([[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) sphere(1);\n",
                     false, &has_3d);
    EXPECT_TRUE(has_3d);
    // A torus pattern is the builder's own Torus primitive: 3D, beside a 2D subtree.
    scanned_subtrees("rotate_extrude($fn = 30) multmatrix([[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) circle(r = 1);\n"
                     "square(2);\n", false, &has_3d);
    EXPECT_TRUE(has_3d);
}

TEST(SubtreeScan, UnclosedArgumentsAreALocatedError) {
    SubtreeScan scan;
    const Status st = scan_subtrees("cube(1);\nhull() {\n  text(text = \"x\", size = [1, 2;\n}\n", "m.csg", 64, false, scan);
    ASSERT_FALSE(st.ok);
    EXPECT_EQ(st.where.line, 3);
    EXPECT_EQ(st.where.column, 8);  // just after the '('
    EXPECT_NE(st.message.find("not closed with ')'"), std::string::npos) << st.message;
    const Status str = scan_subtrees("text(text = \"never closed);\n", "m.csg", 64, false, scan);
    ASSERT_FALSE(str.ok);
    EXPECT_NE(str.message.find("unterminated string"), std::string::npos) << str.message;
}

}  // namespace
}  // namespace csgray::openscad
