// Mesh writers read back by real readers: VTK's STL, OBJ, PLY and XML PolyData readers, the
// .csg importer's STL reader, and openscad's own import() of STL and OFF.
#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "exporters/mesh/mesh_writer.h"
#include "ground_truth/ground_truth.h"
#include "importers/openscad/stl_reader.h"
#include "tests/ground_truth/ground_truth_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using exporters::MeshFormat;

// A box with a spherical dent, from CGAL: curved and flat faces, two leaf ids, coordinates
// that need all 17 digits.
const ground_truth::EvaluatedMesh& sample() {
    static const ground_truth::EvaluatedMesh m = [] {
        Tree t = test::two_leaves(NodeKind::Difference,
                                  test::make_leaf(PrimitiveKind::Box, Affine::scaling({2, 1.5, 1}), 0),
                                  test::make_leaf(PrimitiveKind::Sphere, Affine::translation({1, 0.7, 1}) * Affine::scaling({0.6, 0.6, 0.6}), 1));
        ground_truth::EvaluateOptions o;
        o.use_cache = false;
        o.chord_error = 2e-3;
        ground_truth::EvaluatedMesh out;
        Status st = ground_truth::evaluate(t, o, out);
        EXPECT_TRUE(st.ok) << st.to_string();
        return out;
    }();
    return m;
}

// `path` as VTK's `Reader` reads it; the reader owns the output.
template <class Reader>
vtkSmartPointer<Reader> read_with(const std::string& path) {
    auto reader = vtkSmartPointer<Reader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader;
}

// The polydata's points and triangles equal the mesh's (to `tol`).
void expect_same(vtkPolyData* pd, const TriangleMesh& m, double tol, bool same_order) {
    ASSERT_NE(pd, nullptr);
    ASSERT_EQ(pd->GetNumberOfPolys(), vtkIdType(m.triangles.size()));
    double volume = 0;
    vtkCellArray* polys = pd->GetPolys();
    polys->InitTraversal();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (size_t f = 0; polys->GetNextCell(n, ids); ++f) {
        ASSERT_EQ(n, 3);
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) {
            double xyz[3];
            pd->GetPoint(ids[k], xyz);
            p[k] = {xyz[0], xyz[1], xyz[2]};
            if (same_order) {
                Vec3 q = m.vertices[m.triangles[f][size_t(k)]];
                ASSERT_LE(length(p[k] - q), tol) << "triangle " << f << " corner " << k;
            }
        }
        volume += dot(p[0], cross(p[1], p[2])) / 6;
    }
    EXPECT_NEAR(volume, test::mesh_volume(m), 1e-5 * std::fabs(test::mesh_volume(m)));
}

TEST(MeshExport, FormatsFromExtensions) {
    MeshFormat f;
    ASSERT_TRUE(exporters::mesh_format_from_path("a/b.STL", f));
    EXPECT_EQ(f, MeshFormat::StlBinary);
    ASSERT_TRUE(exporters::mesh_format_from_path("b.stl", f, true));
    EXPECT_EQ(f, MeshFormat::StlAscii);
    ASSERT_TRUE(exporters::mesh_format_from_path("b.off", f));
    EXPECT_EQ(f, MeshFormat::Off);
    ASSERT_TRUE(exporters::mesh_format_from_path("b.obj", f));
    EXPECT_EQ(f, MeshFormat::Obj);
    ASSERT_TRUE(exporters::mesh_format_from_path("b.ply", f));
    EXPECT_EQ(f, MeshFormat::Ply);
    ASSERT_TRUE(exporters::mesh_format_from_path("b.vtp", f));
    EXPECT_EQ(f, MeshFormat::Vtp);
    EXPECT_FALSE(exporters::mesh_format_from_path("b.csg", f));
    EXPECT_FALSE(exporters::mesh_format_from_path("dir.stl/b", f));
}

TEST(MeshExport, StlBothFlavoursReadBackByVtkAndOurReader) {
    const auto& m = sample();
    test::TempDir dir;
    for (MeshFormat f : {MeshFormat::StlBinary, MeshFormat::StlAscii}) {
        std::string path = dir.file(f == MeshFormat::StlBinary ? "b.stl" : "a.stl");
        ASSERT_TRUE(exporters::write_mesh_file(path, m.mesh, f).ok);
        // VTK's reader: an independent parser of both flavours. Binary STL holds float32
        // coordinates, and VTK's reader keeps float points.
        expect_same(read_with<vtkSTLReader>(path)->GetOutput(), m.mesh, 1e-6, true);
        TriangleMesh back;
        ASSERT_TRUE(openscad::read_stl_file(path, back).ok);
        EXPECT_EQ(back.vertices.size(), m.mesh.vertices.size());
        EXPECT_TRUE(test::closed_and_oriented(back));
        EXPECT_NEAR(test::mesh_volume(back), m.volume, 1e-5 * m.volume);
    }
}

TEST(MeshExport, ObjAndPlyReadBackByVtk) {
    const auto& m = sample();
    test::TempDir dir;
    ASSERT_TRUE(exporters::write_mesh_file(dir.file("m.obj"), m.mesh, MeshFormat::Obj, &m.face_leaf).ok);
    expect_same(read_with<vtkOBJReader>(dir.file("m.obj"))->GetOutput(), m.mesh, 1e-6, true);  // VTK's OBJ reader keeps float points
    // The text itself holds every double exactly (shortest round-trip digits).
    std::ifstream text(dir.file("m.obj"));
    std::string tag;
    size_t vertex = 0;
    for (std::string line; std::getline(text, line);) {
        if (line.rfind("v ", 0) != 0) continue;
        std::istringstream in(line.substr(2));
        std::string x, y, z;
        in >> x >> y >> z;
        ASSERT_LT(vertex, m.mesh.vertices.size());
        const Vec3& v = m.mesh.vertices[vertex++];
        ASSERT_EQ(std::stod(x), v.x);
        ASSERT_EQ(std::stod(y), v.y);
        ASSERT_EQ(std::stod(z), v.z);
    }
    EXPECT_EQ(vertex, m.mesh.vertices.size());

    ASSERT_TRUE(exporters::write_mesh_file(dir.file("m.ply"), m.mesh, MeshFormat::Ply, &m.face_leaf).ok);
    expect_same(read_with<vtkPLYReader>(dir.file("m.ply"))->GetOutput(), m.mesh, 1e-6, true);  // VTK's PLY reader keeps float points
}

TEST(MeshExport, VtpKeepsDoublesAndLeafIds) {
    const auto& m = sample();
    test::TempDir dir;
    ASSERT_TRUE(exporters::write_mesh_file(dir.file("m.vtp"), m.mesh, MeshFormat::Vtp, &m.face_leaf).ok);
    auto reader = read_with<vtkXMLPolyDataReader>(dir.file("m.vtp"));
    vtkPolyData* pd = reader->GetOutput();
    expect_same(pd, m.mesh, 0, true);
    vtkDataArray* leaf = pd->GetCellData()->GetArray("leaf");
    ASSERT_NE(leaf, nullptr);
    for (size_t f = 0; f < m.face_leaf.size(); ++f) ASSERT_EQ(int32_t(leaf->GetTuple1(vtkIdType(f))), m.face_leaf[f]);
}

// openscad 2021.01 imports STL and OFF; its re-export of each must be the same solid.
TEST(MeshExport, OpenScadImportsStlAndOff) {
    const auto& m = sample();
    test::TempDir dir;
    for (const char* name : {"m.off", "m.stl"}) {
        MeshFormat f;
        ASSERT_TRUE(exporters::mesh_format_from_path(name, f));
        ASSERT_TRUE(exporters::write_mesh_file(dir.file(name), m.mesh, f).ok);
        std::ofstream(dir.file("import.scad")) << "import(\"" << dir.file(name) << "\");\n";
        std::string log;
        ASSERT_EQ(test::run_command("openscad -o " + dir.file("out.stl") + " " + dir.file("import.scad"), &log), 0) << log;
        TriangleMesh back;
        ASSERT_TRUE(openscad::read_stl_file(dir.file("out.stl"), back).ok);
        EXPECT_TRUE(test::closed_and_oriented(back)) << name;
        EXPECT_NEAR(test::mesh_volume(back), m.volume, 1e-5 * m.volume) << name;
    }
}

TEST(MeshExport, UnwritablePathIsAnErrorAndLeavesNoFile) {
    const auto& m = sample();
    test::TempDir dir;
    for (const char* name : {"m.stl", "m.off", "m.obj", "m.ply", "m.vtp"}) {
        std::string path = dir.file(std::string("missing/") + name);
        MeshFormat f;
        ASSERT_TRUE(exporters::mesh_format_from_path(path, f));
        Status st = exporters::write_mesh_file(path, m.mesh, f);
        EXPECT_FALSE(st.ok) << name;
        EXPECT_NE(st.to_string().find("missing"), std::string::npos) << st.to_string();
        EXPECT_FALSE(std::filesystem::exists(path));
    }
    TriangleMesh bad;
    bad.vertices = {{0, 0, 0}};
    bad.triangles = {{0, 1, 2}};
    // Every format refuses a triangle past the vertex array, VTK's .vtp included (VTK itself
    // would read past the array).
    for (auto [name, f] : {std::pair{"bad.off", MeshFormat::Off}, std::pair{"bad.stl", MeshFormat::StlBinary},
                           std::pair{"bad.vtp", MeshFormat::Vtp}}) {
        Status st = exporters::write_mesh_file(dir.file(name), bad, f);
        EXPECT_FALSE(st.ok) << name;
        EXPECT_NE(st.to_string().find("vertex that does not exist"), std::string::npos) << st.to_string();
        EXPECT_FALSE(std::filesystem::exists(dir.file(name))) << name;
    }
}

}  // namespace
}  // namespace csgray
