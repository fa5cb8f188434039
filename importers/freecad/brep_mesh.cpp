// Built into libcsgray_occt.so (brep_occt_module.h) with hidden visibility: only the entry table
// is exported, so the executable's brep_to_mesh_in_process (brep_mesh_loader.cpp) can never take
// the place of this file's functions.
#include "importers/freecad/brep_mesh.h"
#include "importers/freecad/brep_occt_module.h"

#include <BRepBndLib.hxx>
#include <BinTools.hxx>
#include <BinTools_ShapeSet.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Poly_Triangulation.hxx>
#include <Precision.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

namespace csgray::freecad {

namespace {

// Faces meet along shared edge polygons, but each face's nodes are stored in its own location,
// so the same corner comes back with different rounding: weld within a tolerance, looking in
// the neighbouring grid cells too.
struct Welder {
    double cell;
    std::unordered_map<uint64_t, std::vector<uint32_t>> grid;
    TriangleMesh& mesh;

    static uint64_t key(int64_t x, int64_t y, int64_t z) {
        return (uint64_t(x) * 73856093ull) ^ (uint64_t(y) * 19349663ull) ^ (uint64_t(z) * 83492791ull);
    }
    uint32_t vertex(Vec3 p) {
        int64_t c[3] = {int64_t(std::floor(p.x / cell)), int64_t(std::floor(p.y / cell)), int64_t(std::floor(p.z / cell))};
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    auto it = grid.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
                    if (it == grid.end()) continue;
                    for (uint32_t i : it->second)
                        if (length(mesh.vertices[i] - p) <= cell) return i;
                }
        uint32_t i = uint32_t(mesh.vertices.size());
        mesh.vertices.push_back(p);
        grid[key(c[0], c[1], c[2])].push_back(i);
        return i;
    }
};

size_t count_open_edges(const TriangleMesh& m) {
    // A closed, consistently oriented mesh uses every directed edge once and its reverse once.
    std::map<std::pair<uint32_t, uint32_t>, int> balance;
    for (const auto& t : m.triangles)
        for (int e = 0; e < 3; ++e) {
            uint32_t a = t[e], b = t[(e + 1) % 3];
            if (a < b) ++balance[{a, b}];
            else --balance[{b, a}];
        }
    size_t open = 0;
    for (const auto& [edge, n] : balance) open += size_t(std::abs(n));
    return open;
}

}  // namespace

// brep_to_mesh_in_process's body.
static Status occt_brep_to_mesh(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                         TriangleMesh& mesh, BrepInfo& info, bool binary) {
    mesh = {};
    info = {};
    try {
        TopoDS_Shape shape;
        BRep_Builder builder;
        std::istringstream in(brep, binary ? std::ios::in | std::ios::binary : std::ios::in);
        // OCCT: FreeCAD writes PartShapeN.brp with BRepTools::Write (or .bin with BinTools::Write),
        // so the same library's reader undoes it.
        if (binary) {
            // FreeCAD's binary form (TopoShape::exportBinary): a BinTools_ShapeSet, then the
            // shape's index, location index and orientation, each a BinTools integer.
            BinTools_ShapeSet set;
            set.Read(in);
            Standard_Integer id = 0, loc = 0, orient = 0;
            BinTools::GetInteger(in, id);
            BinTools::GetInteger(in, loc);
            BinTools::GetInteger(in, orient);
            if (in && id > 0 && id <= set.NbShapes()) {
                if (loc < 0 || loc > set.Locations().NbLocations() || orient < 0 || orient > 3)
                    return Status::error(where, "stored binary shape has an invalid location or orientation");
                shape = set.Shape(id);
                shape.Location(set.Locations().Location(loc));
                shape.Orientation(static_cast<TopAbs_Orientation>(orient));
            } else if (in && id > set.NbShapes()) {
                return Status::error(where, "stored binary shape names shape " + std::to_string(id) + " of " +
                                                std::to_string(set.NbShapes()));
            }
        } else {
            BRepTools::Read(shape, in, builder);
        }
        if (shape.IsNull()) {
            if (!binary && brep.find("CASCADE Topology") == std::string::npos && !brep.empty())
                return Status::error(where, "stored shape is not an OpenCASCADE BRep");
            return Status::success();  // an empty shape (a body without features)
        }
        TopExp_Explorer solids(shape, TopAbs_SOLID);
        info.has_solid = solids.More();
        if (!info.has_solid) return Status::success();
        if (!options.tessellate || options.measure_volume) {
            GProp_GProps props;
            // OCCT: exact volume from the analytic surfaces, for the stale-shape check and tests.
            BRepGProp::VolumeProperties(shape, props);
            info.volume = props.Mass();
        }
        if (!options.tessellate) return Status::success();

        Bnd_Box box;
        BRepBndLib::Add(shape, box);
        box.SetGap(0.0);  // as FreeCAD measures it before choosing the deflection
        double x0, y0, z0, x1, y1, z1;
        box.Get(x0, y0, z0, x1, y1, z1);
        double diag = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
        if (!std::isfinite(diag) || diag <= 0) return Status::error(where, "stored shape has no finite extent");
        const BrepTolerance& tol = options.tolerance;
        if (!(tol.deviation > 0) || !(tol.angular_deflection > 0) || !std::isfinite(tol.deviation) ||
            !std::isfinite(tol.angular_deflection))
            return Status::error(where, "tessellation tolerance must be positive (Deviation " + std::to_string(tol.deviation) +
                                            " %, AngularDeflection " + std::to_string(tol.angular_deflection) + " deg)");
        // FreeCAD's deflection (ViewProviderPartExt::updateVisual); OCCT 7.6 refuses 0, which a
        // flat shape of one vertex would give.
        double chord = std::max(tol.chord(x1 - x0, y1 - y0, z1 - z0), Precision::Confusion());
        // A triangulation saved in the file (the GUI may store one) is dropped, as FreeCAD does
        // before meshing: the picture comes from the geometry at this tolerance, not from
        // whatever mesh a file carries.
        BRepTools::Clean(shape, Standard_True);
        // OCCT: fills each face's Poly_Triangulation; edges shared by faces get one polygon.
        BRepMesh_IncrementalMesh mesher(shape, chord, Standard_False, tol.angular_deflection * M_PI / 180.0,
                                        options.in_parallel ? Standard_True : Standard_False);
        Welder weld{1e-7 * diag, {}, mesh};
        // FreeCAD numbers faces over the whole shape, each shared face once (ignoring orientation).
        TopTools_IndexedMapOfShape face_map;
        TopExp::MapShapes(shape, TopAbs_FACE, face_map);
        info.faces = uint32_t(face_map.Extent());
        size_t untriangulated = 0;
        for (; solids.More(); solids.Next()) {
            for (TopExp_Explorer faces(solids.Current(), TopAbs_FACE); faces.More(); faces.Next()) {
                const TopoDS_Face& face = TopoDS::Face(faces.Current());
                TopLoc_Location loc;
                Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
                if (tri.IsNull()) {
                    ++untriangulated;
                    continue;
                }
                gp_Trsf to_world = loc.Transformation();
                std::vector<uint32_t> ids(size_t(tri->NbNodes()) + 1);
                for (int i = 1; i <= tri->NbNodes(); ++i) {
                    gp_Pnt p = tri->Node(i).Transformed(to_world);
                    ids[size_t(i)] = weld.vertex({p.X(), p.Y(), p.Z()});
                }
                const uint32_t face_index = uint32_t(std::max(face_map.FindIndex(face), 1) - 1);
                bool reversed = face.Orientation() == TopAbs_REVERSED;
                for (int i = 1; i <= tri->NbTriangles(); ++i) {
                    int a, b, c;
                    tri->Triangle(i).Get(a, b, c);
                    if (reversed) std::swap(b, c);
                    uint32_t ia = ids[size_t(a)], ib = ids[size_t(b)], ic = ids[size_t(c)];
                    if (ia == ib || ib == ic || ia == ic) continue;
                    mesh.triangles.push_back({ia, ib, ic});
                    info.triangle_faces.push_back(face_index);
                }
            }
        }
        if (untriangulated) return Status::error(where, std::to_string(untriangulated) + " faces could not be tessellated");
        double six_volume = 0;
        for (const auto& t : mesh.triangles)
            six_volume += dot(mesh.vertices[t[0]], cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
        if (six_volume < 0)
            for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
        info.open_edges = count_open_edges(mesh);
    } catch (const Standard_Failure& e) {
        return Status::error(where, std::string("OpenCASCADE cannot read the stored shape: ") + e.GetMessageString());
    } catch (const std::exception& e) {
        return Status::error(where, std::string("cannot read the stored shape: ") + e.what());
    }
    return Status::success();
}

}  // namespace csgray::freecad

extern "C" __attribute__((visibility("default"))) const csgray::freecad::OcctReaderEntryPoints*
csgray_occt_reader_entry_points() {
    static const csgray::freecad::OcctReaderEntryPoints table = [] {
        csgray::freecad::OcctReaderEntryPoints t;
        t.brep_to_mesh = &csgray::freecad::occt_brep_to_mesh;
        return t;
    }();
    return &table;
}
