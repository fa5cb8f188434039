// What the read-ahead hands the BRep workers (importers/freecad/fcstd_breps.cpp): each shape the
// picture needs, once. A PartDesign body is drawn from its own stored shape, which is its Tip's
// placed by the body, so the Tip's stored shape is not read as well (it was, doubling the OCCT
// work of every PartDesign document), nor what lies inside a hidden App::Part. Counted with the
// pool's own stats (brep_pool.h).
#include <gtest/gtest.h>

#include "fcstd_builder.h"
#include "importers/freecad/brep_pool.h"
#include "importers/freecad/fcstd_archive.h"

namespace csgray {
namespace {

using namespace test::fcstd;

std::string box_brep() {
    // The box FreeCAD 0.20 saved for breps.FCStd's FilletBase.
    std::unique_ptr<freecad::Archive> fixture;
    EXPECT_TRUE(freecad::Archive::open(test::source_path("tests/importers/freecad/fixtures/breps.FCStd"), Limits{}, {}, fixture).ok);
    std::string brep;
    if (fixture) {
        EXPECT_TRUE(fixture->read("PartShape2.brp", brep).ok);
    }
    return brep;
}

Status read_counting(const test::TempDir& dir, const Entries& entries, Tree& tree, freecad::BrepPoolStats& stats) {
    write_zip(dir.file("doc.FCStd"), entries);
    freecad::FcstdReadOptions options;
    options.mesh.stats = &stats;
    return freecad::read_fcstd_file(dir.file("doc.FCStd"), tree, nullptr, options);
}

TEST(FreecadReadAhead, ABodysTipIsReadOnceAsTheBody) {
    const std::string brep = box_brep();
    ASSERT_FALSE(brep.empty());
    test::TempDir dir;
    const std::string body = group({"Pad"}) + link("Tip", "Pad") + shape("PartShape.brp");
    Tree tree;
    freecad::BrepPoolStats stats;
    Status st = read_counting(dir,
                              {{"Document.xml", document({{"PartDesign::Body", "Body", body},
                                                          {"PartDesign::Pad", "Pad", shape("PartShape1.brp")}})},
                               {"PartShape.brp", brep},
                               {"PartShape1.brp", brep}},
                              tree, stats);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 1u);
    EXPECT_EQ(tree.primitives[0].where.object, "Body");
    EXPECT_EQ(stats.shapes, 1u);  // the body's; before: the Pad's too
    EXPECT_EQ(stats.forked, 1u);
}

TEST(FreecadReadAhead, AVisibleFeatureBesideTheTipIsStillRead) {
    // FreeCAD draws a body's other visible features too (fcstd_show.cpp): their shapes are needed.
    const std::string brep = box_brep();
    test::TempDir dir;
    const std::string body = group({"Pad", "Pocket"}) + link("Tip", "Pocket") + shape("PartShape.brp");
    Tree tree;
    freecad::BrepPoolStats stats;
    Status st = read_counting(dir,
                              {{"Document.xml", document({{"PartDesign::Body", "Body", body},
                                                          {"PartDesign::Pad", "Pad", shape("PartShape1.brp")},
                                                          {"PartDesign::Pocket", "Pocket", shape("PartShape2.brp")}})},
                               {"PartShape.brp", brep},
                               {"PartShape1.brp", brep},
                               {"PartShape2.brp", brep}},
                              tree, stats);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 2u);  // the body (for its Tip) and the visible Pad
    EXPECT_EQ(stats.shapes, 2u);
}

TEST(FreecadReadAhead, NothingInsideAHiddenPartIsRead) {
    // FreeCAD shows nothing inside a hidden App::Part, whatever the members' own Visibility;
    // nested one level down here, beside a shown Part whose member is read.
    const std::string brep = box_brep();
    test::TempDir dir;
    Tree tree;
    freecad::BrepPoolStats stats;
    Status st = read_counting(
        dir,
        {{"Document.xml",
          document({{"App::Part", "Hidden", group({"Inner"}) + visibility(false)},
                    {"App::Part", "Inner", group({"Buried"})},
                    {"Part::Feature", "Buried", shape("PartShape.brp")},
                    {"App::Part", "Shown", group({"Kept"})},
                    {"Part::Feature", "Kept", shape("PartShape1.brp")}})},
         {"PartShape.brp", brep},
         {"PartShape1.brp", brep}},
        tree, stats);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 1u);
    EXPECT_EQ(tree.primitives[0].where.object, "Kept");
    EXPECT_EQ(stats.shapes, 1u);  // before: Buried's too
}

}  // namespace
}  // namespace csgray
