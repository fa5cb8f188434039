// FreeCAD 1.0's look: its view providers save neither ShapeColor nor DiffuseColor but one
// ShapeAppearance (App::PropertyMaterialList) per object. The installed freecadcmd (0.20) cannot
// write one (and writes no GuiDocument.xml at all), so these archives are built by hand in
// FreeCAD 1.0's format as its source states it (App/PropertyStandard.cpp, SaveDocFile, format
// version 3): in GuiDocument.xml
//   <Property name="ShapeAppearance" type="App::PropertyMaterialList">
//     <MaterialList file="ShapeAppearance" version="3"/></Property>
// and in the named archive entry a uint32 count, then per material four packed colours
// (ambient, diffuse, specular, emissive: r << 24 | g << 16 | b << 8 | a), a float shininess and
// a float transparency (0..1), then per material three length-prefixed strings (image, image
// path, uuid), all little-endian. The expected colours are the bytes written here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "fcstd_builder.h"
#include "importers/freecad/fcstd_archive.h"

namespace csgray {
namespace {

using namespace test::fcstd;

struct Material {
    uint32_t diffuse;  // packed
    float transparency;
};

template <class T>
void put(std::string& out, T v) {
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    out.append(b, sizeof v);
}

// FreeCAD 1.0's data file for `materials`; `dev_version` writes the negative int32 that 1.0's
// development builds put before the count (their files have no version attribute).
std::string material_list(const std::vector<Material>& materials, bool with_strings = true, int32_t dev_version = 0) {
    std::string out;
    if (dev_version < 0) put(out, dev_version);
    put(out, uint32_t(materials.size()));
    for (const Material& m : materials) {
        put(out, uint32_t(0x333333ff));  // ambient
        put(out, m.diffuse);
        put(out, uint32_t(0x545454ff));  // specular
        put(out, uint32_t(0x000000ff));  // emissive
        put(out, 0.9f);                  // shininess
        put(out, m.transparency);
    }
    if (with_strings)
        for (size_t k = 0; k < materials.size() * 3; ++k) put(out, uint32_t(0));  // three empty strings each
    return out;
}

std::string gui_document(const std::string& object, const std::string& properties) {
    return "<?xml version='1.0' encoding='utf-8'?>\n<Document SchemaVersion=\"1\" HasExpansion=\"1\">"
           "<ViewProviderData Count=\"1\"><ViewProvider name=\"" +
           object + "\" expanded=\"0\"><Properties Count=\"1\">" + properties +
           "</Properties></ViewProvider></ViewProviderData></Document>";
}

std::string appearance_property(bool versioned = true) {
    return std::string("<Property name=\"ShapeAppearance\" type=\"App::PropertyMaterialList\"><MaterialList "
                       "file=\"ShapeAppearance\"") +
           (versioned ? " version=\"3\"" : "") + "/></Property>";
}

void expect_color(const Color& c, uint32_t packed, float alpha) {
    EXPECT_FLOAT_EQ(c.r, float((packed >> 24) & 0xff) / 255.f);
    EXPECT_FLOAT_EQ(c.g, float((packed >> 16) & 0xff) / 255.f);
    EXPECT_FLOAT_EQ(c.b, float((packed >> 8) & 0xff) / 255.f);
    EXPECT_FLOAT_EQ(c.a, alpha);
}

// A document of one Part::Box "Box" whose view provider holds `properties`, with `data` as its
// ShapeAppearance entry, read into `tree`: it must load with the one primitive.
::testing::AssertionResult read_box(const test::TempDir& dir, const std::string& properties, const std::string& data, Tree& tree,
                                    Diagnostics* warnings = nullptr) {
    const Status st = import(dir, {{"Document.xml", document({{"Part::Box", "Box", box_properties()}})},
                                   {"GuiDocument.xml", gui_document("Box", properties)},
                                   {"ShapeAppearance", data}},
                             &tree, warnings);
    if (!st.ok) return ::testing::AssertionFailure() << st.to_string();
    if (tree.primitives.size() != 1) return ::testing::AssertionFailure() << tree.primitives.size() << " primitives";
    return ::testing::AssertionSuccess();
}

TEST(FreecadAppearance, OneMaterialColoursTheWholeShapeWithItsTransparency) {
    test::TempDir dir;
    Tree tree;
    ASSERT_TRUE(read_box(dir, appearance_property(), material_list({{0x3366ccffu, 0.25f}}), tree));
    ASSERT_TRUE(tree.primitives[0].has_color);
    expect_color(tree.primitives[0].color, 0x3366ccffu, 0.75f);  // the packed alpha is not FreeCAD 1.0's opacity
}

TEST(FreecadAppearance, WinsOverAShapeColorInTheSameViewProvider) {
    // FreeCAD 1.0 draws ShapeAppearance; a ShapeColor beside it (a hand-edited file) is the old name.
    test::TempDir dir;
    const std::string props =
        "<Property name=\"ShapeColor\" type=\"App::PropertyColor\"><PropertyColor value=\"4278190080\"/></Property>" +
        appearance_property();
    Tree tree;
    ASSERT_TRUE(read_box(dir, props, material_list({{0x10ff20ffu, 0.f}}), tree));
    expect_color(tree.primitives[0].color, 0x10ff20ffu, 1.f);
}

TEST(FreecadAppearance, DevelopmentBuildFilesWithoutVersionAreRead) {
    test::TempDir dir;
    Tree tree;
    ASSERT_TRUE(read_box(dir, appearance_property(false), material_list({{0xff8000ffu, 0.5f}}, false, -1), tree));
    expect_color(tree.primitives[0].color, 0xff8000ffu, 0.5f);
}

TEST(FreecadAppearance, ShortDataWarnsAndKeepsFreecadsDefaultGrey) {
    test::TempDir dir;
    std::string data = material_list({{0xff0000ffu, 0.f}, {0x00ff00ffu, 0.f}}, false);
    data.resize(data.size() - 10);  // the second material cut short
    Tree tree;
    Diagnostics warnings;
    ASSERT_TRUE(read_box(dir, appearance_property(), data, tree, &warnings));
    expect_color(tree.primitives[0].color, 0xccccccffu, 1.f);  // FreeCAD's default 0.8 grey
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].message.find("ShapeAppearance"), std::string::npos) << warnings[0].message;
    EXPECT_EQ(warnings[0].where.object, "Box");
}

TEST(FreecadAppearance, OneMaterialPerFaceColoursEachFace) {
    // The box BRep FreeCAD 0.20 saved for breps.FCStd's FilletBase (a Part::Box 10 x 10 x 10
    // placed at x = 20). OCCT's box (BRepPrim_GWedge) numbers its faces -x, +x, -y, +y, -z, +z,
    // which is the order FreeCAD lists per-face colours in (Face1..Face6).
    std::unique_ptr<freecad::Archive> fixture;
    ASSERT_TRUE(freecad::Archive::open(test::source_path("tests/importers/freecad/fixtures/breps.FCStd"), Limits{}, {}, fixture).ok);
    std::string brep;
    ASSERT_TRUE(fixture->read("PartShape2.brp", brep).ok);
    const std::vector<Material> faces = {{0xff0000ffu, 0.f}, {0x00ff00ffu, 0.f}, {0x0000ffffu, 0.f},
                                         {0xffff00ffu, 0.f}, {0x00ffffffu, 0.f}, {0xff00ffffu, 0.5f}};
    test::TempDir dir;
    Tree tree;
    Status st = import(dir, {{"Document.xml", document({{"Part::Feature", "Block", shape("PartShape.brp")}})},
                             {"PartShape.brp", brep},
                             {"GuiDocument.xml", gui_document("Block", appearance_property())},
                             {"ShapeAppearance", material_list(faces)}},
                       &tree);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(tree.primitives.size(), 1u);
    ASSERT_EQ(tree.primitives[0].kind, PrimitiveKind::Mesh);
    const TriangleMesh& mesh = tree.meshes.at(tree.primitives[0].shape);
    ASSERT_EQ(mesh.triangle_colors.size(), mesh.triangles.size());
    ASSERT_GE(mesh.triangles.size(), 12u);
    for (size_t k = 0; k < mesh.triangles.size(); ++k) {
        const auto& t = mesh.triangles[k];
        const Vec3 n = cross(mesh.vertices[t[1]] - mesh.vertices[t[0]], mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        int axis = 0;
        for (int a = 1; a < 3; ++a)
            if (std::fabs(n[a]) > std::fabs(n[axis])) axis = a;
        const int face = 2 * axis + (n[axis] > 0 ? 1 : 0);
        SCOPED_TRACE("triangle " + std::to_string(k) + ", face " + std::to_string(face + 1));
        expect_color(mesh.triangle_colors[k], faces[face].diffuse, 1.f - faces[face].transparency);
    }
}

}  // namespace
}  // namespace csgray
