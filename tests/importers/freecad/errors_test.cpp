// Hand-built FreeCAD documents: each error the importer promises, with the message and the
// object or line it names, plus what only GUI-saved files hold (GuiDocument.xml colours).
// Archives are written here with libzip so that every trick (missing entries, traversal names,
// bombs, lying XML) can be built exactly.
#include <gtest/gtest.h>

#include <fstream>

#include "fcstd_builder.h"

namespace csgray {
namespace {

using namespace test::fcstd;

void expect_error(const Status& st, const std::string& text, const std::string& object = "") {
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find(text), std::string::npos) << st.to_string();
    EXPECT_EQ(st.where.object, object) << st.to_string();
}

TEST(FreecadErrors, ValidMinimalDocumentImports) {
    // The builder above makes documents the importer accepts: the errors below are the edits.
    test::TempDir dir;
    Tree tree;
    Status st = import(dir, {{"Document.xml", document({{"Part::Box", "Box", box_properties()}})}}, &tree);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 1u);
    EXPECT_EQ(tree.primitives[0].kind, PrimitiveKind::Box);
}

TEST(FreecadErrors, MissingDocumentXml) {
    test::TempDir dir;
    expect_error(import(dir, {{"PartShape.brp", "x"}}), "archive has no Document.xml");
}

TEST(FreecadErrors, NotAZipArchive) {
    test::TempDir dir;
    std::string path = dir.file("doc.FCStd");
    std::ofstream(path) << "<Document/>";
    Tree tree;
    expect_error(freecad::read_fcstd_file(path, tree), "cannot open as a FreeCAD document");
}

TEST(FreecadErrors, MalformedXmlNamesLineAndColumn) {
    test::TempDir dir;
    std::string xml = "<?xml version='1.0'?>\n<Document>\n  <Objects>\n    <Object type=\"Part::Box\" name=\"B\"\n  </Objects>\n";
    Status st = import(dir, {{"Document.xml", xml}});
    expect_error(st, "Document.xml is malformed XML");
    EXPECT_EQ(st.where.line, 5) << st.to_string();
    EXPECT_GT(st.where.column, 0);
}

TEST(FreecadErrors, XmlNestedTooDeep) {
    test::TempDir dir;
    std::string xml = "<Document>";
    for (int i = 0; i < 200; ++i) xml += "<a>";
    for (int i = 0; i < 200; ++i) xml += "</a>";
    expect_error(import(dir, {{"Document.xml", xml + "</Document>"}}), "nests elements deeper than 64");
}

TEST(FreecadErrors, UnknownTypeIsNamed) {
    test::TempDir dir;
    expect_error(import(dir, {{"Document.xml", document({{"Mesh::Feature", "Scan", ""}})}}),
                 "unknown object type 'Mesh::Feature'", "Scan");
}

TEST(FreecadErrors, LinkToMissingObject) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"Part::Box", "Box", box_properties()},
                                                        {"Part::Cut", "Cut", link("Base", "Box") + link("Tool", "Gone")}})}});
    expect_error(st, "property 'Tool' links to missing object 'Gone'", "Cut");
}

TEST(FreecadErrors, CyclicBooleanLinks) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"Part::Box", "Box", box_properties()},
                                                        {"Part::Cut", "A", link("Base", "B") + link("Tool", "Box")},
                                                        {"Part::Fuse", "B", link("Base", "A") + link("Tool", "Box")}})}});
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("cyclic link: "), std::string::npos) << st.to_string();
    EXPECT_NE(st.message.find("A -> B -> A"), std::string::npos) << st.to_string();
}

TEST(FreecadErrors, CyclicContainers) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"App::Part", "P1", group({"P2"})},
                                                        {"App::Part", "P2", group({"P1"})}})}});
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("cyclic container Group: P1 -> P2 -> P1"), std::string::npos) << st.to_string();
}

TEST(FreecadErrors, PathTraversalEntryName) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({})}, {"../../etc/evil.brp", "x"}});
    expect_error(st, "archive entry name '../../etc/evil.brp' escapes the archive");
}

TEST(FreecadErrors, PathTraversalShapeFile) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"Part::Feature", "F", shape("../outside.brp")}})}});
    expect_error(st, "refusing archive entry name '../outside.brp'", "F");
}

TEST(FreecadErrors, ZipBombRefused) {
    test::TempDir dir;
    // 4 MiB of spaces deflate to a few KiB: a ratio no FreeCAD file has.
    std::string xml = document({}) + std::string(4 << 20, ' ');
    expect_error(import(dir, {{"Document.xml", xml}}), "a zip bomb?");
}

TEST(FreecadErrors, GarbageStoredShape) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"Part::Feature", "F", shape("PartShape.brp")}})},
                             {"PartShape.brp", "this is not a BRep"}});
    expect_error(st, "not an OpenCASCADE BRep", "F");
}

TEST(FreecadErrors, MissingStoredShape) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"Part::Feature", "F", shape("PartShape.brp")}})}});
    expect_error(st, "stored shape 'PartShape.brp' is missing from the archive", "F");
}

TEST(FreecadErrors, BadParameters) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"Part::Box", "Box", length("Length", 1) + length("Width", 0) +
                                                                                 length("Height", 1)}})}});
    expect_error(st, "Width must be positive", "Box");
    st = import(dir, {{"Document.xml", document({{"Part::Box", "Box", length("Length", 1)}})}});
    expect_error(st, "has no property 'Width'", "Box");
}

TEST(FreecadImport, GuiDocumentColoursApplyToTheShownObject) {
    test::TempDir dir;
    std::string gui =
        "<Document SchemaVersion=\"1\"><ViewProviderData Count=\"1\"><ViewProvider name=\"Cut\"><Properties>"
        "<Property name=\"ShapeColor\" type=\"App::PropertyColor\"><PropertyColor value=\"4278255360\"/></Property>"
        "</Properties></ViewProvider></ViewProviderData></Document>";  // 0xff00ff00: red and blue full
    Tree tree;
    Status st = import(dir, {{"Document.xml", document({{"Part::Box", "A", box_properties()},
                                                        {"Part::Box", "B", box_properties()},
                                                        {"Part::Cut", "Cut", link("Base", "A") + link("Tool", "B")}})},
                             {"GuiDocument.xml", gui}},
                       &tree);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 2u);
    for (const Primitive& p : tree.primitives) {
        EXPECT_TRUE(p.has_color);
        EXPECT_FLOAT_EQ(p.color.r, 1.f);
        EXPECT_FLOAT_EQ(p.color.g, 0.f);
        EXPECT_FLOAT_EQ(p.color.b, 1.f);
    }
}

}  // namespace
}  // namespace csgray
