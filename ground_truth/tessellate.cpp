#include "ground_truth/tessellate.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "exporters/convex_faces.h"
#include "exporters/number_text.h"
#include "importers/openscad/csg_nodes.h"
#include "importers/openscad/csg_reader.h"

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

// Reads back as the same double, as the .csg writer writes numbers.
std::string number(double v) {
    std::string s;
    exporters::append_number(s, v);
    return s;
}

// The .csg importer's faceted reading of one sphere()/cylinder() statement: OpenSCAD's own
// tessellation, reused rather than re-implemented (importers/openscad/csg_nodes.cpp).
Status openscad_faceted(const std::string& statement, const TessellationOptions& o, const SourceLocation& where,
                        Tree& parsed) {
    std::string text = statement.substr(0, statement.size() - 2) + ", $fn = " + number(o.fn) + ", $fa = " + number(o.fa) +
                       ", $fs = " + number(o.fs) + ");";
    openscad::CsgReadOptions read;
    read.fidelity = openscad::Fidelity::Faceted;
    if (Status st = openscad::parse_csg(text, where.to_string(), parsed, nullptr, read); !st.ok)
        return Status::error(where, "faceting: " + st.message);
    if (parsed.empty() || parsed.primitives.size() != 1) return Status::error(where, "faceting gave no solid");
    return Status::success();
}

// Moves the single leaf of `parsed` into `out` as a replacement for `p`, placed by `place`.
void adopt(const Tree& parsed, const Affine& place, Primitive p, Tree& out, uint32_t node) {
    const Primitive& q = parsed.primitives[0];
    p.kind = q.kind;
    p.transform = place * q.transform;
    if (q.kind == PrimitiveKind::ConvexPolyhedron) {
        p.shape = uint32_t(out.polyhedra.size());
        out.polyhedra.push_back(parsed.polyhedra[q.shape]);
    } else {
        p.shape = uint32_t(out.meshes.size());
        out.meshes.push_back(parsed.meshes[q.shape]);
    }
    out.primitives[out.nodes[node].primitive] = p;
}

// rotate_extrude() translate([major, 0]) circle(r = minor), as OpenSCAD 2021.01 builds a torus:
// the circle's fragments from its radius, points from angle 0; the sweep's fragments from the
// largest x, rings from `start` (OpenSCAD's full turn starts at 180 degrees, checked against its
// own export in tests/ground_truth/evaluate_test.cpp).
TriangleMesh torus_mesh(int sweep, int circle, double minor, double start = 0) {
    TriangleMesh m;
    for (int j = 0; j < sweep; ++j) {
        double u = start + 2 * M_PI * j / sweep;
        for (int i = 0; i < circle; ++i) {
            double v = 2 * M_PI * i / circle;
            double r = 1 + minor * std::cos(v);
            m.vertices.push_back({r * std::cos(u), r * std::sin(u), minor * std::sin(v)});
        }
    }
    auto at = [&](int j, int i) { return uint32_t((j % sweep) * circle + (i % circle)); };
    for (int j = 0; j < sweep; ++j)
        for (int i = 0; i < circle; ++i) {
            // Outward: d/du x d/dv points away from the tube's axis for this ordering.
            m.triangles.push_back({at(j, i), at(j + 1, i), at(j + 1, i + 1)});
            m.triangles.push_back({at(j, i), at(j + 1, i + 1), at(j, i + 1)});
        }
    return m;
}

// Segments of a circle of radius r whose chords stay within e of it.
int segments_for(double r, double e, int minimum) {
    if (!(r > e)) return minimum;
    double n = std::ceil(M_PI / std::acos(1 - e / r));
    return std::max(minimum, int(std::min(n, 1e5)));
}

TriangleMesh unit_box() {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) m.vertices.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
    // Two outward triangles per face of [0,1]^3 (bit 0 = x, 1 = y, 2 = z).
    const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

// Unit sphere, latitude-longitude. A triangle inscribed in the unit sphere is at most
// 1 - sqrt(1 - rho^2) from it (rho its circumradius); with steps of delta in both angles rho
// stays under sin(delta / sqrt(2)), so delta = sqrt(2) acos(1 - e) keeps the error within e.
TriangleMesh unit_sphere(double e) {
    double delta = std::sqrt(2.0) * std::acos(1 - std::min(e, 0.5));
    int n = std::max(8, int(std::ceil(2 * M_PI / delta)));
    int rings = std::max(3, int(std::ceil(M_PI / delta)));
    n = std::min(n, 4096), rings = std::min(rings, 2048);
    TriangleMesh m;
    m.vertices.push_back({0, 0, 1});
    for (int i = 1; i < rings; ++i) {
        double phi = M_PI * i / rings;
        for (int j = 0; j < n; ++j) {
            double th = 2 * M_PI * j / n;
            m.vertices.push_back({std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi)});
        }
    }
    m.vertices.push_back({0, 0, -1});
    const uint32_t south = uint32_t(m.vertices.size() - 1);
    auto at = [&](int ring, int j) { return uint32_t(1 + (ring - 1) * n + (j % n)); };
    for (int j = 0; j < n; ++j) m.triangles.push_back({0, at(1, j), at(1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i)
        for (int j = 0; j < n; ++j) {
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    for (int j = 0; j < n; ++j) m.triangles.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
    return m;
}

// The local frustum (radius r0 at z = 0, r1 at z = 1) with n sides; a zero radius is an apex,
// each cap a fan around its centre.
TriangleMesh unit_cone(double r0, double r1, int n) {
    TriangleMesh m;
    auto ring = [&](double r, double z) {
        uint32_t first = uint32_t(m.vertices.size());
        if (r > 0)
            for (int j = 0; j < n; ++j) m.vertices.push_back({r * std::cos(2 * M_PI * j / n), r * std::sin(2 * M_PI * j / n), z});
        else
            m.vertices.push_back({0, 0, z});
        return first;
    };
    const uint32_t bottom = ring(r0, 0), top = ring(r1, 1);
    const uint32_t un = uint32_t(n);
    auto b = [&](uint32_t j) { return r0 > 0 ? bottom + j % un : bottom; };
    auto t = [&](uint32_t j) { return r1 > 0 ? top + j % un : top; };
    for (uint32_t j = 0; j < un; ++j) {
        if (r0 > 0) m.triangles.push_back({b(j), b(j + 1), t(j + 1)});
        if (r1 > 0) m.triangles.push_back({b(j), t(j + 1), t(j)});
    }
    if (r0 > 0) {
        uint32_t c = uint32_t(m.vertices.size());
        m.vertices.push_back({0, 0, 0});
        for (uint32_t j = 0; j < un; ++j) m.triangles.push_back({c, b(j + 1), b(j)});
    }
    if (r1 > 0) {
        uint32_t c = uint32_t(m.vertices.size());
        m.vertices.push_back({0, 0, 1});
        for (uint32_t j = 0; j < un; ++j) m.triangles.push_back({c, t(j), t(j + 1)});
    }
    return m;
}

TriangleMesh convex_mesh(const ConvexPolyhedron& poly) {
    exporters::PolygonSoup soup = exporters::convex_faces(poly);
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

int openscad_torus_sweep(double major_world, double minor_world, const TessellationOptions& o) {
    return openscad::openscad_fragments(major_world + minor_world, o.fn, o.fs, o.fa);
}

}  // namespace

Status facet_tree(const Tree& in, const TessellationOptions& options, Tree& out) {
    out = in;
    for (uint32_t node = 0; node < out.nodes.size(); ++node) {
        if (out.nodes[node].kind != NodeKind::Leaf) continue;
        const Primitive p = out.primitives[out.nodes[node].primitive];
        Tree parsed;
        if (p.kind == PrimitiveKind::Sphere) {
            const double r = max_stretch(p.transform, 3);
            if (Status st = openscad_faceted("sphere(r = " + number(r) + ");", options, p.where, parsed); !st.ok) return st;
            adopt(parsed, p.transform * Affine::scaling({1 / r, 1 / r, 1 / r}), p, out, node);
        } else if (p.kind == PrimitiveKind::Cone) {
            const double r = max_stretch(p.transform, 2);
            const std::string call = "cylinder(h = 1, r1 = " + number(p.cone_r0 * r) + ", r2 = " + number(p.cone_r1 * r) +
                                     ", center = false);";
            if (Status st = openscad_faceted(call, options, p.where, parsed); !st.ok) return st;
            adopt(parsed, p.transform * Affine::scaling({1 / r, 1 / r, 1}), p, out, node);
        } else if (p.kind == PrimitiveKind::Torus) {
            const double major = max_stretch(p.transform, 2), minor = p.torus_minor * major;
            const int circle = openscad::openscad_fragments(minor, options.fn, options.fs, options.fa);
            const int sweep = openscad_torus_sweep(major, minor, options);
            Primitive q = p;
            q.kind = PrimitiveKind::Mesh;
            q.shape = uint32_t(out.meshes.size());
            // A horn torus (minor 1) pinches at its centre, which no manifold mesh can; pull it
            // in by a part in a million, far below any faceting error.
            out.meshes.push_back(torus_mesh(sweep, circle, std::min(p.torus_minor, 1 - 1e-6), M_PI));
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
        case PrimitiveKind::Box: out = placed(unit_box(), a); break;
        case PrimitiveKind::ConvexPolyhedron:
            if (p.shape >= tree.polyhedra.size()) return Status::error(p.where, "the polyhedron's shape index is out of range");
            out = placed(convex_mesh(tree.polyhedra[p.shape]), a);
            break;
        case PrimitiveKind::Mesh:
            if (p.shape >= tree.meshes.size()) return Status::error(p.where, "the mesh's shape index is out of range");
            out = placed(tree.meshes[p.shape], a);
            break;
        case PrimitiveKind::Sphere: out = placed(unit_sphere(o.chord_error / max_stretch(a, 3)), a); break;
        case PrimitiveKind::Cone: {
            // The side's chords sag by at most r (1 - cos(pi / n)) in the local frame.
            const double e = o.chord_error / max_stretch(a, 3);
            out = placed(unit_cone(p.cone_r0, p.cone_r1, segments_for(1, e, 8)), a);
            break;
        }
        case PrimitiveKind::Torus: {
            // Half the budget to each direction: the two sags add up at a quad's centre.
            const double e = 0.5 * o.chord_error / max_stretch(a, 3);
            const double minor = std::min(p.torus_minor, 1 - std::min(e, 1e-6));
            out = placed(torus_mesh(segments_for(1 + minor, e, 8), segments_for(minor, e, 6), minor), a);
            break;
        }
    }
    return Status::success();
}

}  // namespace csgray::ground_truth
