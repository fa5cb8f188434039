// The one-shot rule (optimizer/one_shot.h): a deep operand is always optimized, a shallow tree
// only while it is small against the frame. Heights are counted by hand from flatten()'s
// left-deep binarisation and checked against flatten() itself.
#include <gtest/gtest.h>

#include "core/flatten.h"
#include "optimizer/one_shot.h"
#include "scenes/cheese.h"

namespace csgray {
namespace {

Tree chain(NodeKind kind, int leaves) {
    Tree t;
    std::vector<uint32_t> ids;
    for (int i = 0; i < leaves; ++i) {
        Primitive p;
        p.kind = PrimitiveKind::Sphere;
        p.transform = Affine::translation({0.001 * i, 0, 0});  // all overlapping: flatten keeps them
        p.input_index = uint32_t(i);
        ids.push_back(t.add_leaf(p));
    }
    t.root = t.add_operation(kind, ids);
    return t;
}

TEST(OneShot, ADeepDifferenceIsOptimizedWhateverTheFrame) {
    Tree t = chain(NodeKind::Difference, 200);  // binarised: a chain of height 199
    EXPECT_EQ(flatten(t).height, 199u);
    optimizer::OneShotDecision d = optimizer::decide_one_shot(t, 1);
    EXPECT_TRUE(d.optimize) << d.why;
    EXPECT_EQ(d.deepest_operand, 199u);
}

TEST(OneShot, TheRootUnionsOperandsCountNotTheUnion) {
    // A union of 200 spheres is as deep as the difference, but the CPU tracer registers its
    // operands separately: shallow, and 200 primitives against 100 pixels is not worth optimizing.
    Tree t = chain(NodeKind::Union, 200);
    optimizer::OneShotDecision d = optimizer::decide_one_shot(t, 100);
    EXPECT_FALSE(d.optimize) << d.why;
    EXPECT_EQ(d.deepest_operand, 0u);
    EXPECT_TRUE(optimizer::decide_one_shot(t, 200 * optimizer::kPixelsPerPrimitive + 1).optimize);
}

TEST(OneShot, TheDenseCheeseIsOptimized) {
    Tree t = scenes::generate_cheese(scenes::dense_cheese_params(), 1, "cheese-dense");
    optimizer::OneShotDecision d = optimizer::decide_one_shot(t, 1);
    EXPECT_TRUE(d.optimize);
    EXPECT_EQ(d.deepest_operand, flatten(t).height);  // the root is the difference itself
}

}  // namespace
}  // namespace csgray
