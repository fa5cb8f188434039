// The VTK side of vtp_writer.h, built as libcsgray_vtp.so (vtp_module.h) with hidden visibility:
// only the entry table is exported.
#include "exporters/mesh/vtp_module.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

namespace csgray::exporters {

namespace {

Status vtk_encode_vtp(const TriangleMesh& mesh, const std::vector<int32_t>* face_leaf, std::string& out) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();  // the mesh's doubles, not float: a ground truth is not rounded
    points->SetNumberOfPoints(vtkIdType(mesh.vertices.size()));
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        points->SetPoint(vtkIdType(i), mesh.vertices[i].x, mesh.vertices[i].y, mesh.vertices[i].z);
    vtkNew<vtkCellArray> polys;
    for (const auto& t : mesh.triangles) {
        vtkIdType ids[3] = {vtkIdType(t[0]), vtkIdType(t[1]), vtkIdType(t[2])};
        polys->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetPolys(polys);
    if (face_leaf && face_leaf->size() == mesh.triangles.size()) {
        vtkNew<vtkIntArray> leaf;
        leaf->SetName("leaf");
        leaf->SetNumberOfValues(vtkIdType(face_leaf->size()));
        for (size_t i = 0; i < face_leaf->size(); ++i) leaf->SetValue(vtkIdType(i), (*face_leaf)[i]);
        data->GetCellData()->AddArray(leaf);
    }
    // VTK writes into a string, then core/atomic_file puts it in place whole; VTK's own file output
    // would leave a partial file behind on failure.
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(data);
    writer->SetDataModeToBinary();
    writer->SetWriteToOutputString(1);
    if (writer->Write() != 1) return Status::error({}, "VTK could not encode the mesh");
    out = writer->GetOutputString();
    return Status::success();
}

}  // namespace

}  // namespace csgray::exporters

extern "C" __attribute__((visibility("default"))) const csgray::exporters::VtpEntryPoints* csgray_vtp_entry_points() {
    static const csgray::exporters::VtpEntryPoints table = [] {
        csgray::exporters::VtpEntryPoints t;
        t.encode_vtp = &csgray::exporters::vtk_encode_vtp;
        return t;
    }();
    return &table;
}
