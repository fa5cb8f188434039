// The dense cheese (`csgray scene cheese --variant dense`): 8,000 holes whose volumes, read back
// from the generated spheres' transforms, add up to twice the block's; no board; deterministic.
#include <gtest/gtest.h>

#include <cmath>

#include "scenes/scenes.h"

namespace csgray {
namespace {

TEST(DenseCheese, EightThousandHolesTwiceTheBlocksVolume) {
    scenes::GeneratedScene s;
    ASSERT_TRUE(scenes::generate_scene("cheese", std::string_view("dense"), 1, s).ok);
    EXPECT_EQ(s.label, "cheese-dense");
    ASSERT_EQ(s.tree.primitives.size(), 8001u);
    EXPECT_EQ(s.tree.nodes[s.tree.root].kind, NodeKind::Difference);  // no board: the block is the root
    double holes = 0, block = 0;
    for (const Primitive& p : s.tree.primitives) {
        double det = std::fabs(p.transform.determinant());
        if (p.kind == PrimitiveKind::Sphere) holes += 4.0 / 3.0 * M_PI * det;
        if (p.kind == PrimitiveKind::Box) block += det;
    }
    EXPECT_NEAR(holes / block, 2.0, 1e-9);
}

TEST(DenseCheese, SameSeedSameSceneOtherSeedOther) {
    scenes::GeneratedScene a, b, c;
    ASSERT_TRUE(scenes::generate_scene("cheese", std::string_view("dense"), 7, a).ok);
    ASSERT_TRUE(scenes::generate_scene("cheese", std::string_view("dense"), 7, b).ok);
    ASSERT_TRUE(scenes::generate_scene("cheese", std::string_view("dense"), 8, c).ok);
    EXPECT_EQ(a.tree.primitives[5].transform.m, b.tree.primitives[5].transform.m);
    EXPECT_NE(a.tree.primitives[5].transform.m, c.tree.primitives[5].transform.m);
}

TEST(DenseCheese, OnlyForCheese) {
    scenes::GeneratedScene s;
    EXPECT_FALSE(scenes::generate_scene("city", std::string_view("dense"), 1, s).ok);
    EXPECT_FALSE(scenes::generate_scene("cheese", std::string_view("densest"), 1, s).ok);
}

}  // namespace
}  // namespace csgray
