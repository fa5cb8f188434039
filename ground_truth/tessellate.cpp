#include "ground_truth/tessellate.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/limits.h"
#include "core/convex_faces.h"
#include "geometry/openscad_facets.h"
#include "geometry/polyhedron.h"
#include "geometry/smooth_tessellation.h"
#include "geometry/unit_shapes.h"

namespace csgray::ground_truth {

namespace {

// Largest singular value of the linear part restricted to the first `columns` local axes: how
// far the transform stretches a unit of the local frame at most (power iteration on A^T A).
double max_stretch(const Affine& a, int columns) {
    double g[3][3] = {};
    for (int i = 0; i < columns; ++i)
        for (int j = 0; j < columns; ++j)
            for (int k = 0; k < 3; ++k) g[i][j] += a.m[k][i] * a.m[k][j];
    double v[3] = {1, 0.7, 0.3}, lambda = 0;
    for (int it = 0; it < 100; ++it) {
        double w[3] = {};
        for (int i = 0; i < columns; ++i)
            for (int j = 0; j < columns; ++j) w[i] += g[i][j] * v[j];
        double n = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        if (!(n > 0)) break;
        for (int i = 0; i < 3; ++i) v[i] = w[i] / n;
        lambda = n;
    }
    return std::sqrt(lambda);
}

// The facets as the .csg importer's --fidelity faceted turns them into a leaf (csg_nodes.cpp's
// set_faceted): `p` replaced by the same ConvexPolyhedron (or mesh), placed by `place`.
Status adopt(const geometry::Facets& facets, const Affine& place, Primitive p, Tree& out, uint32_t node) {
    geometry::PolyhedronShape shape = geometry::make_polyhedron(facets.points, facets.faces);
    if (shape.kind == geometry::PolyhedronShape::Kind::Empty) return Status::error(p.where, "faceting gave no solid");
    p.transform = place;
    if (shape.kind == geometry::PolyhedronShape::Kind::Convex) {
        p.kind = PrimitiveKind::ConvexPolyhedron;
        p.shape = uint32_t(out.polyhedra.size());
        out.polyhedra.push_back(std::move(shape.convex));
    } else {
        p.kind = PrimitiveKind::Mesh;
        p.shape = uint32_t(out.meshes.size());
        out.meshes.push_back(std::move(shape.mesh));
    }
    out.primitives[out.nodes[node].primitive] = p;
    return Status::success();
}

// OpenSCAD's fragments for a radius, with the options' special variables.
int fragments(double r, const TessellationOptions& o) { return geometry::openscad_fragments(r, o.fn, o.fs, o.fa); }

TriangleMesh convex_mesh(const ConvexPolyhedron& poly) {
    PolygonSoup soup = convex_faces(poly);
    TriangleMesh m;
    m.vertices = soup.points;
    for (const auto& f : soup.faces)
        for (size_t k = 2; k < f.size(); ++k) m.triangles.push_back({f[0], f[k - 1], f[k]});
    return m;
}

TriangleMesh placed(TriangleMesh m, const Affine& a) {
    for (Vec3& v : m.vertices) v = a.point(v);
    return m;
}

}  // namespace

Status facet_tree(const Tree& in, const TessellationOptions& options, Tree& out) {
    out = in;
    for (uint32_t node = 0; node < out.nodes.size(); ++node) {
        if (out.nodes[node].kind != NodeKind::Leaf) continue;
        const Primitive p = out.primitives[out.nodes[node].primitive];
        if (p.kind == PrimitiveKind::Sphere) {
            const double r = max_stretch(p.transform, 3);
            if (!(r > 0) || !std::isfinite(r)) return Status::error(p.where, "faceting gave no solid");
            const int n = fragments(r, options);
            // As the importer refuses `sphere($fn=1e6)` before a single point exists.
            if (Status lim = check_mesh_triangles(options.limits, 2 * uint64_t(n) * uint64_t(geometry::openscad_sphere_rings(n)), p.where);
                !lim.ok)
                return Status::error(p.where, "faceting: " + lim.message);
            if (Status st = adopt(geometry::openscad_sphere(r, n), p.transform * Affine::scaling({1 / r, 1 / r, 1 / r}), p, out,
                                  node);
                !st.ok)
                return st;
        } else if (p.kind == PrimitiveKind::Cone) {
            // cylinder(h = 1, r1 = cone_r0 r, r2 = cone_r1 r, center = false).
            const double r = max_stretch(p.transform, 2), r1 = p.cone_r0 * r, r2 = p.cone_r1 * r;
            if (!(r1 >= 0 && r2 >= 0 && (r1 > 0 || r2 > 0)) || !std::isfinite(r1) || !std::isfinite(r2))
                return Status::error(p.where, "faceting gave no solid");
            const int n = fragments(std::max(r1, r2), options);
            if (Status lim = check_mesh_triangles(options.limits, 4 * uint64_t(n), p.where); !lim.ok)
                return Status::error(p.where, "faceting: " + lim.message);
            if (Status st = adopt(geometry::openscad_cylinder(r1, r2, 0, 1, n), p.transform * Affine::scaling({1 / r, 1 / r, 1}), p,
                                  out, node);
                !st.ok)
                return st;
        } else if (p.kind == PrimitiveKind::Torus) {
            const double major = max_stretch(p.transform, 2), minor = p.torus_minor * major;
            const geometry::TorusFragments n =
                geometry::openscad_torus_fragments(major, minor, options.fn, options.fs, options.fa);
            Primitive q = p;
            q.kind = PrimitiveKind::Mesh;
            q.shape = uint32_t(out.meshes.size());
            // A horn torus (minor 1) pinches at its centre, which no manifold mesh can; pull it
            // in by a part in a million, far below any faceting error.
            out.meshes.push_back(geometry::openscad_unit_torus(n, std::min(p.torus_minor, 1 - 1e-6)));
            out.primitives[out.nodes[node].primitive] = q;
        }
    }
    return Status::success();
}

Status tessellate_leaf(const Tree& tree, const Primitive& p, const TessellationOptions& o, TriangleMesh& out) {
    const Affine& a = p.transform;
    // A singular transform squashes the leaf to no volume: empty, as flatten() treats it.
    if (!is_invertible(a)) return out = TriangleMesh{}, Status::success();
    if (o.mode == Tessellation::Faceted &&
        (p.kind == PrimitiveKind::Sphere || p.kind == PrimitiveKind::Cone || p.kind == PrimitiveKind::Torus)) {
        // One leaf through facet_tree, so both entry points facet identically.
        Tree one;
        uint32_t leaf = one.add_leaf(p);
        one.root = leaf;
        Tree faceted;
        if (Status st = facet_tree(one, o, faceted); !st.ok) return st;
        return tessellate_leaf(faceted, faceted.primitives[0], {Tessellation::Smooth, o.chord_error, o.fn, o.fa, o.fs}, out);
    }
    if (!(o.chord_error > 0)) return Status::error(p.where, "the chord error must be positive");
    switch (p.kind) {
        case PrimitiveKind::Box: out = placed(geometry::unit_box_mesh(), a); break;
        case PrimitiveKind::ConvexPolyhedron:
            if (p.shape >= tree.polyhedra.size()) return Status::error(p.where, "the polyhedron's shape index is out of range");
            out = placed(convex_mesh(tree.polyhedra[p.shape]), a);
            break;
        case PrimitiveKind::Mesh:
            if (p.shape >= tree.meshes.size()) return Status::error(p.where, "the mesh's shape index is out of range");
            out = placed(tree.meshes[p.shape], a);
            break;
        // Each chord error in the leaf's local frame: its largest stretch maps it to the world's.
        case PrimitiveKind::Sphere: out = placed(geometry::smooth_unit_sphere(o.chord_error / max_stretch(a, 3)), a); break;
        case PrimitiveKind::Cone:
            out = placed(geometry::smooth_unit_cone(p.cone_r0, p.cone_r1, o.chord_error / max_stretch(a, 3)), a);
            break;
        case PrimitiveKind::Torus:
            out = placed(geometry::smooth_unit_torus(p.torus_minor, o.chord_error / max_stretch(a, 3)), a);
            break;
    }
    return Status::success();
}

}  // namespace csgray::ground_truth
