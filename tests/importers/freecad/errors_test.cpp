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

TEST(FreecadImport, ObjectsWithoutGeometryAreSkippedWithOneNote) {
    // A drawing, a FEM analysis, a mesh feature, a spreadsheet: skipped, named once by type;
    // the origin is structure and not worth naming. The box still imports.
    test::TempDir dir;
    Tree tree;
    Diagnostics notes;
    Status st = import(dir, {{"Document.xml", document({{"TechDraw::DrawPage", "Page", ""}, {"Fem::FemAnalysis", "Analysis", ""},
                                                        {"Fem::FemAnalysis", "Analysis001", ""}, {"Mesh::Feature", "Scan", ""},
                                                        {"App::Origin", "Origin", ""}, {"Part::Box", "Box", box_properties()}})}},
                       &tree, &notes);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_EQ(tree.primitives.size(), 1u);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0].severity, Diagnostic::Severity::Note);
    EXPECT_EQ(notes[0].message,
              "skipped 4 object(s) without geometry: Fem::FemAnalysis (2), Mesh::Feature, TechDraw::DrawPage");
}

TEST(FreecadImport, AnUnknownTypeWithAStoredShapeUsesIt) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"Some::NewFeature", "New", shape("PartShape.brp")}})}});
    // Its shape is used: so the missing entry is an error, naming the object.
    expect_error(st, "stored shape 'PartShape.brp' is missing from the archive", "New");
}

TEST(FreecadErrors, LinkToAMissingFileNamesIt) {
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"App::Link", "L", xlink("Box", "parts/gone.FCStd")}})}});
    expect_error(st, "links to 'Box' in 'parts/gone.FCStd', but '" + dir.file("parts/gone.FCStd") + "' does not exist", "L");
}

TEST(FreecadErrors, LinkToAnObjectTheOtherFileLacks) {
    test::TempDir dir;
    Tree tree;
    ASSERT_TRUE(import(dir, {{"Document.xml", document({{"Part::Box", "Box", box_properties()}})}}, &tree, nullptr, "lib.FCStd").ok);
    Status st = import(dir, {{"Document.xml", document({{"App::Link", "L", xlink("Gone", "lib.FCStd")}})}});
    expect_error(st, "links to object 'Gone', which '" + dir.file("lib.FCStd") + "' does not have", "L");
}

TEST(FreecadErrors, LinkCycleAcrossFilesNamesTheChain) {
    // a.FCStd's link shows b.FCStd's link, which shows a.FCStd's link again.
    test::TempDir dir;
    Tree tree;
    ASSERT_NO_FATAL_FAILURE(write_zip(dir.file("b.FCStd"), {{"Document.xml", document({{"App::Link", "LB", xlink("LA", "a.FCStd")}})}}));
    Status st = import(dir, {{"Document.xml", document({{"App::Link", "LA", xlink("LB", "b.FCStd")}})}}, &tree, nullptr,
                       "a.FCStd");
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("cyclic link: " + dir.file("a.FCStd") + ": LA -> " + dir.file("b.FCStd") + ": LB -> " +
                              dir.file("a.FCStd") + ": LA"),
              std::string::npos)
        << st.to_string();
}

TEST(FreecadErrors, LinkCycleThroughAContainer) {
    // A link inside the App::Part it shows.
    test::TempDir dir;
    Status st = import(dir, {{"Document.xml", document({{"App::Part", "P", group({"L", "Box"})},
                                                        {"App::Link", "L", xlink("P")},
                                                        {"Part::Box", "Box", box_properties()}})}});
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("cyclic link: " + dir.file("doc.FCStd") + ": L -> " + dir.file("doc.FCStd") + ": L"),
              std::string::npos)
        << st.to_string();
}

TEST(FreecadImport, LinkedDocumentsAreFoundRelativeToTheLinkingOne) {
    // sub/asm.FCStd links ../lib/part.FCStd, opened from another working directory: the path is
    // relative to the linking document's folder, as FreeCAD resolves it.
    test::TempDir dir;
    ASSERT_EQ(test::run_command("mkdir -p " + dir.file("lib") + " " + dir.file("sub")), 0);
    Tree tree;
    ASSERT_TRUE(import(dir, {{"Document.xml", document({{"Part::Box", "Box", box_properties()}})}}, &tree, nullptr,
                       "lib/part.FCStd").ok);
    Status st = import(dir, {{"Document.xml", document({{"App::Link", "L", xlink("Box", "../lib/part.FCStd")}})}}, &tree,
                       nullptr, "sub/asm.FCStd");
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 1u);
    EXPECT_EQ(tree.primitives[0].where.file, dir.file("lib/part.FCStd"));
}

TEST(FreecadImport, VisibilityComesFromGuiDocumentWhenDocumentXmlHasNone) {
    // FreeCAD 0.18 and older: Visibility only in the view provider.
    test::TempDir dir;
    std::string gui =
        "<Document SchemaVersion=\"1\"><ViewProviderData Count=\"1\"><ViewProvider name=\"Hidden\"><Properties>"
        "<Property name=\"Visibility\" type=\"App::PropertyBool\"><Bool value=\"false\"/></Property>"
        "</Properties></ViewProvider></ViewProviderData></Document>";
    Tree tree;
    Status st = import(dir, {{"Document.xml", document({{"Part::Box", "Hidden", box_properties()},
                                                        {"Part::Box", "Shown", box_properties()}})},
                             {"GuiDocument.xml", gui}},
                       &tree);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 1u);
    EXPECT_EQ(tree.primitives[0].where.object, "Shown");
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
    Status st = import(dir, {{"Document.xml", document({{"Part::Box", "A", box_properties() + visibility(false)},
                                                        {"Part::Box", "B", box_properties() + visibility(false)},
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
