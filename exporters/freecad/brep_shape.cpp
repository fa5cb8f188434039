// Built into libcsgray_occt.so (importers/freecad/brep_occt_module.h) with hidden visibility: only
// the entry table is exported.
#include "exporters/freecad/brep_shape.h"

#include <BRepBuilderAPI_GTransform.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepLib.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepTools.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Solid.hxx>
#include <gp_GTrsf.hxx>

#include <algorithm>
#include <sstream>

#include "core/convex_faces.h"
#include "geometry/unit_shapes.h"
#include "importers/freecad/brep_occt_module.h"

namespace csgray::exporters::freecad {

namespace {

struct Polygons {
    std::vector<Vec3> points;  // world space
    std::vector<std::vector<uint32_t>> faces;  // counter-clockwise seen from outside, before the map
};

Polygons unit_box() {
    Polygons p;
    const std::array<Vec3, 8> corners = geometry::unit_box_corners();
    p.points.assign(corners.begin(), corners.end());
    for (const auto& q : geometry::kUnitBoxQuads) p.faces.push_back({q[0], q[1], q[2], q[3]});
    return p;
}

Polygons local_polygons(const Tree& tree, const Primitive& p) {
    if (p.kind == PrimitiveKind::Box) return unit_box();
    if (p.kind == PrimitiveKind::ConvexPolyhedron) {
        PolygonSoup soup = convex_faces(tree.polyhedra[p.shape]);
        return {std::move(soup.points), std::move(soup.faces)};
    }
    const TriangleMesh& m = tree.meshes[p.shape];
    Polygons out{m.vertices, {}};
    out.faces.reserve(m.triangles.size());
    for (const auto& t : m.triangles) out.faces.push_back({t[0], t[1], t[2]});
    return out;
}

gp_Pnt point(Vec3 v) { return gp_Pnt(v.x, v.y, v.z); }

// Planar faces through the mapped vertices, sewn and closed. A mirror (det < 0) turns every
// face inside out, so its corners are taken in reverse.
Status polygon_solid(const Tree& tree, const Primitive& p, TopoDS_Shape& shape) {
    Polygons poly = local_polygons(tree, p);
    Box bounds;
    for (Vec3& v : poly.points) bounds.expand(v = p.transform.point(v));
    const bool mirrored = p.transform.determinant() < 0;
    // Sewing merges the shared edges of neighbouring faces; the vertices are shared exactly, so
    // a tolerance far below any feature only absorbs rounding.
    BRepBuilderAPI_Sewing sewing(1e-7 * std::max(bounds.diagonal(), 1e-12));
    int faces = 0;
    for (auto& f : poly.faces) {
        if (mirrored) std::reverse(f.begin() + 1, f.end());
        BRepBuilderAPI_MakePolygon wire;
        for (uint32_t v : f) wire.Add(point(poly.points[v]));
        wire.Close();
        if (!wire.IsDone()) continue;  // a degenerate (zero-area) face bounds nothing
        BRepBuilderAPI_MakeFace face(wire.Wire(), Standard_True);
        if (!face.IsDone()) continue;
        sewing.Add(face.Face());
        ++faces;
    }
    if (faces < 4) return Status::error(p.where, std::string("the ") + to_string(p.kind) + " has fewer than 4 faces");
    sewing.Perform();
    BRepBuilderAPI_MakeSolid solid;
    int shells = 0;
    for (TopExp_Explorer it(sewing.SewedShape(), TopAbs_SHELL); it.More(); it.Next(), ++shells) solid.Add(TopoDS::Shell(it.Current()));
    if (shells == 0) return Status::error(p.where, std::string("the ") + to_string(p.kind) + "'s faces do not sew into a shell");
    TopoDS_Solid result = solid.Solid();
    // OrientClosedSolid fails on an open shell: a mesh with holes is no solid for FreeCAD either.
    if (!BRepLib::OrientClosedSolid(result)) return Status::error(p.where, std::string("the ") + to_string(p.kind) + " is not closed");
    shape = result;
    return Status::success();
}

// Cone or torus under a general affine map, through NURBS.
TopoDS_Shape mapped_revolution(const Primitive& p) {
    TopoDS_Shape local;
    if (p.kind == PrimitiveKind::Torus) local = BRepPrimAPI_MakeTorus(1.0, p.torus_minor).Shape();
    else if (p.cone_r0 == p.cone_r1) local = BRepPrimAPI_MakeCylinder(p.cone_r0, 1.0).Shape();
    else local = BRepPrimAPI_MakeCone(p.cone_r0, p.cone_r1, 1.0).Shape();
    // Both shapes are symmetric in x, so a mirrored map is replaced by the same map after x -> -x,
    // which keeps OCCT's faces facing out.
    Affine a = p.transform;
    if (a.determinant() < 0) a = a * Affine::scaling({-1, 1, 1});
    gp_GTrsf g(gp_Mat(a.m[0][0], a.m[0][1], a.m[0][2], a.m[1][0], a.m[1][1], a.m[1][2], a.m[2][0], a.m[2][1], a.m[2][2]),
               gp_XYZ(a.m[0][3], a.m[1][3], a.m[2][3]));
    return BRepBuilderAPI_GTransform(local, g, Standard_True).Shape();
}

}  // namespace

// primitive_brep's body.
static Status occt_primitive_brep(const Tree& tree, const Primitive& p, std::string& brep_text) {
    try {
        TopoDS_Shape shape;
        if (p.kind == PrimitiveKind::Cone || p.kind == PrimitiveKind::Torus) {
            shape = mapped_revolution(p);
        } else if (p.kind == PrimitiveKind::Sphere) {
            return Status::error(p.where, "a sphere is always a Part::Sphere or Part::Ellipsoid");
        } else if (Status st = polygon_solid(tree, p, shape); !st.ok) {
            return st;
        }
        if (!BRepCheck_Analyzer(shape).IsValid())
            return Status::error(p.where, std::string("OCCT finds the ") + to_string(p.kind) + "'s solid invalid");
        std::ostringstream os;
        // Format version 1 without triangulation: what every FreeCAD since 0.x reads.
        BRepTools::Write(shape, os, Standard_False, Standard_False, TopTools_FormatVersion_VERSION_1);
        brep_text = os.str();
        return Status::success();
    } catch (const Standard_Failure& e) {
        return Status::error(p.where, std::string("OCCT failed on the ") + to_string(p.kind) + ": " + e.GetMessageString());
    }
}

}  // namespace csgray::exporters::freecad

extern "C" __attribute__((visibility("default"))) const csgray::freecad::OcctWriterEntryPoints*
csgray_occt_writer_entry_points() {
    static const csgray::freecad::OcctWriterEntryPoints table = [] {
        csgray::freecad::OcctWriterEntryPoints t;
        t.primitive_brep = &csgray::exporters::freecad::occt_primitive_brep;
        return t;
    }();
    return &table;
}
