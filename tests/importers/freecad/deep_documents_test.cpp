// Documents whose structure is deep though their XML is flat: containers nested through Group
// links and boolean chains through Base links, far beyond what a recursive walk would survive.
// Each must import with placements composed along the whole chain.
#include <gtest/gtest.h>

#include "fcstd_builder.h"

namespace csgray {
namespace {

using namespace test::fcstd;

std::string shift_x(double x) {
    return "<Property name=\"Placement\" type=\"App::PropertyPlacement\"><PropertyPlacement Px=\"" + std::to_string(x) +
           "\" Py=\"0\" Pz=\"0\" Q0=\"0\" Q1=\"0\" Q2=\"0\" Q3=\"1\"/></Property>";
}

TEST(FreecadDeepDocuments, HundredThousandNestedContainers) {
    const int n = 100000;
    std::vector<Obj> objects;
    for (int i = 0; i < n; ++i)
        objects.push_back({"App::Part", "P" + std::to_string(i),
                           shift_x(1) + group({i + 1 < n ? "P" + std::to_string(i + 1) : std::string("Box")})});
    objects.push_back({"Part::Box", "Box", box_properties()});
    test::TempDir dir;
    Tree tree;
    Status st = import(dir, {{"Document.xml", document(objects)}}, &tree);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 1u);
    EXPECT_DOUBLE_EQ(tree.primitives[0].transform.m[0][3], double(n));  // every container's shift
}

TEST(FreecadDeepDocuments, FiftyThousandDeepBooleanChain) {
    const int n = 50000;
    // Every operand hidden, as FreeCAD's GUI leaves them: only the last fuse shows.
    std::vector<Obj> objects{{"Part::Box", "Box", box_properties() + visibility(false)},
                             {"Part::Box", "F0", box_properties() + visibility(false)}};
    for (int i = 1; i <= n; ++i)
        objects.push_back({"Part::Fuse", "F" + std::to_string(i),
                           link("Base", "F" + std::to_string(i - 1)) + link("Tool", "Box") + visibility(i == n)});
    test::TempDir dir;
    Tree tree;
    Status st = import(dir, {{"Document.xml", document(objects)}}, &tree);
    ASSERT_TRUE(st.ok) << st.to_string();
    // The shared tool is copied per use: one leaf per level plus the innermost base.
    EXPECT_EQ(tree.primitives.size(), size_t(n) + 1);
    uint32_t depth = 0;
    for (uint32_t node = tree.root; tree.nodes[node].kind != NodeKind::Leaf; node = tree.nodes[node].children[0]) ++depth;
    EXPECT_EQ(depth, uint32_t(n));
}

TEST(FreecadDeepDocuments, ArraysOfArraysStopAtTheNodeLimit) {
    // A billion instances of a thousand instances of an empty folder: nothing to build, so only
    // the instance count can stop it, at --max-nodes, and fast.
    auto count = [](long n) {
        return "<Property name=\"ElementCount\" type=\"App::PropertyIntegerConstraint\"><Integer value=\"" +
               std::to_string(n) + "\"/></Property>";
    };
    std::vector<Obj> objects{{"App::DocumentObjectGroup", "Empty", ""},
                             {"App::Link", "Inner", xlink("Empty") + count(1000) + visibility(false)},
                             {"App::Link", "Outer", xlink("Inner") + count(1000000000)}};
    test::TempDir dir;
    write_zip(dir.file("doc.FCStd"), {{"Document.xml", document(objects)}});
    freecad::FcstdReadOptions options;
    options.limits.nodes = 100000;
    Tree tree;
    Status st = freecad::read_fcstd_file(dir.file("doc.FCStd"), tree, nullptr, options);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("link instances"), std::string::npos) << st.to_string();
    EXPECT_NE(st.message.find("--max-nodes"), std::string::npos) << st.to_string();
}

}  // namespace
}  // namespace csgray
