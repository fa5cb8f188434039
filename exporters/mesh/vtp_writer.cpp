#include "exporters/mesh/vtp_writer.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include "core/atomic_file.h"

namespace csgray::exporters {

Status encode_vtp(const TriangleMesh& mesh, const std::vector<int32_t>* face_leaf, std::string& out) {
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

Status write_vtp_file(const std::string& path, const TriangleMesh& mesh, const std::vector<int32_t>* face_leaf) {
    std::string bytes;
    if (Status st = encode_vtp(mesh, face_leaf, bytes); !st.ok) return st.where.file = path, st;
    return write_file_atomically(path, bytes);
}

}  // namespace csgray::exporters
