#include "ground_truth/nef_fallback.h"

#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>

#include <cmath>
#include <limits>
#include <unordered_map>

namespace csgray::ground_truth::cgal {

namespace {

using Nef = CGAL::Nef_polyhedron_3<Kernel>;

// A face's supporting plane in doubles, unit normal n and offset d = n . p: Nef polyhedra keep no
// per-face attributes, so a result face gets the leaf of the input face on its plane.
struct PlaneLeaf {
    double n[3], d;
    int32_t leaf;
};

bool plane_of(const Vec3& a, const Vec3& b, const Vec3& c, double (&n)[3], double& d) {
    const Vec3 x = cross(b - a, c - a);
    const double len = length(x);
    if (!(len > 0) || !std::isfinite(len)) return false;
    n[0] = x.x / len, n[1] = x.y / len, n[2] = x.z / len;
    // Unoriented: a subtrahend's faces are turned in a difference's result and keep their leaf.
    const double lead = std::fabs(n[0]) > 1e-3 ? n[0] : std::fabs(n[1]) > 1e-3 ? n[1] : n[2];
    if (lead < 0) n[0] = -n[0], n[1] = -n[1], n[2] = -n[2];
    d = n[0] * a.x + n[1] * a.y + n[2] * a.z;
    return true;
}

Vec3 to_vec(const Kernel::Point_3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }

uint64_t plane_key(const double (&n)[3], double d) {
    // 1e-6 cells: faces on one plane agree far closer, unless a sliver's rounded normal wobbles,
    // in which case the nearest plane is looked for among all.
    uint64_t h = 1469598103934665603ull;
    for (double x : {n[0], n[1], n[2], d}) {
        h ^= uint64_t(int64_t(std::llround(x * 1e6)));
        h *= 1099511628211ull;
    }
    return h;
}

}  // namespace

struct NefSolid {
    Nef nef;
    std::vector<PlaneLeaf> planes;
};

void NefDeleter::operator()(NefSolid* s) const { delete s; }

NefPtr nef_from_mesh(const Mesh& mesh) {
    NefPtr out(new NefSolid{Nef(mesh), {}});
    const auto [leaf, has_leaf] = mesh.property_map<FaceIndex, int32_t>(kLeafProperty);
    for (FaceIndex f : mesh.faces()) {
        Vec3 p[3];
        int k = 0;
        for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            if (k < 3) p[k++] = to_vec(mesh.point(v));
        PlaneLeaf pl;
        if (k == 3 && plane_of(p[0], p[1], p[2], pl.n, pl.d)) pl.leaf = has_leaf ? leaf[f] : -1, out->planes.push_back(pl);
    }
    return out;
}

void nef_combine(NefSolid& a, NefSolid&& b, NodeKind op) {
    switch (op) {
        case NodeKind::Union: a.nef = a.nef + b.nef; break;
        case NodeKind::Intersection: a.nef = a.nef * b.nef; break;
        case NodeKind::Difference: a.nef = a.nef - b.nef; break;
        case NodeKind::Leaf: break;
    }
    a.planes.insert(a.planes.end(), b.planes.begin(), b.planes.end());
}

void nef_transform(NefSolid& a, const Affine& t) {
    const auto& m = t.m;
    a.nef.transform(Kernel::Aff_transformation_3(m[0][0], m[0][1], m[0][2], m[0][3], m[1][0], m[1][1], m[1][2], m[1][3], m[2][0],
                                                 m[2][1], m[2][2], m[2][3]));
    for (PlaneLeaf& p : a.planes) {
        // A point of the plane and its normal, mapped (the normal by the inverse transpose,
        // which for the rigid and scaled maps used here is the map's linear part up to scale,
        // renormalised; an unfound plane falls back to the nearest).
        const Vec3 q = t.point(Vec3{p.n[0] * p.d, p.n[1] * p.d, p.n[2] * p.d});
        const Vec3 n = t.vector(Vec3{p.n[0], p.n[1], p.n[2]});
        const double len = length(n);
        if (!(len > 0)) continue;
        p.n[0] = n.x / len, p.n[1] = n.y / len, p.n[2] = n.z / len;
        const double lead = std::fabs(p.n[0]) > 1e-3 ? p.n[0] : std::fabs(p.n[1]) > 1e-3 ? p.n[1] : p.n[2];
        if (lead < 0) p.n[0] = -p.n[0], p.n[1] = -p.n[1], p.n[2] = -p.n[2];
        p.d = p.n[0] * q.x + p.n[1] * q.y + p.n[2] * q.z;
    }
}

bool nef_empty(const NefSolid& a) { return a.nef.is_empty(); }
size_t nef_face_count(const NefSolid& a) { return a.nef.number_of_facets(); }

bool nef_to_mesh(const NefSolid& a, Mesh& out) {
    if (!a.nef.is_simple()) return false;
    Mesh mesh;
    CGAL::convert_nef_polyhedron_to_polygon_mesh(a.nef, mesh, true);
    LeafMap leaf = mesh.add_property_map<FaceIndex, int32_t>(kLeafProperty, -1).first;
    std::unordered_map<uint64_t, int32_t> by_key;
    for (const PlaneLeaf& p : a.planes) by_key.emplace(plane_key(p.n, p.d), p.leaf);
    for (FaceIndex f : mesh.faces()) {
        Vec3 p[3];
        int k = 0;
        for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            if (k < 3) p[k++] = to_vec(mesh.point(v));
        double n[3], d;
        if (k != 3 || !plane_of(p[0], p[1], p[2], n, d)) continue;
        if (auto it = by_key.find(plane_key(n, d)); it != by_key.end()) {
            leaf[f] = it->second;
            continue;
        }
        double best = std::numeric_limits<double>::infinity();
        for (const PlaneLeaf& q : a.planes) {
            const double e = std::fabs(n[0] - q.n[0]) + std::fabs(n[1] - q.n[1]) + std::fabs(n[2] - q.n[2]) + std::fabs(d - q.d);
            if (e < best) best = e, leaf[f] = q.leaf;
        }
    }
    out = std::move(mesh);
    return true;
}

void nef_corners(const NefSolid& a, std::vector<Vec3>& out) {
    out.clear();
    for (auto v = a.nef.vertices_begin(); v != a.nef.vertices_end(); ++v) out.push_back(to_vec(v->point()));
}

}  // namespace csgray::ground_truth::cgal
