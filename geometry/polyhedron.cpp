#include "geometry/polyhedron.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "geometry/face_triangulation.h"

namespace csgray::geometry {

namespace {

// Exported coordinates carry 6 significant digits, so coplanar points of a convex solid come back
// up to ~1e-6 (relative) off their plane. A tolerance too small only costs speed (the solid stays
// an exact mesh); one too large would hull a slightly concave solid, so stay close to the noise.
constexpr double kPlaneTolerance = 4e-6;
// Every vertex is tested against every plane; past this many tests the mesh path is cheaper.
constexpr double kConvexTestBudget = 5e7;

// Whether a face lies in one plane (within `tol`) and turns one way round its Newell normal.
bool planar_convex(const std::vector<Vec3>& verts, const uint32_t* c, size_t n, double tol) {
    Vec3 normal;
    for (size_t k = 0; k < n; ++k) {
        const Vec3 &a = verts[c[k]], &b = verts[c[(k + 1) % n]];
        normal = normal + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    }
    const double len = length(normal);
    if (!(len > 0)) return true;  // no area: nothing to choose
    normal = normal / len;
    const double d = dot(normal, verts[c[0]]);
    for (size_t k = 0; k < n; ++k) {
        if (std::fabs(dot(normal, verts[c[k]]) - d) > tol) return false;
        const Vec3 &a = verts[c[k]], &b = verts[c[(k + 1) % n]], &e = verts[c[(k + 2) % n]];
        if (dot(cross(b - a, e - b), normal) < -tol * length(b - a)) return false;
    }
    return true;
}

struct Edge {
    uint32_t lo, hi;
    bool forward;  // traversed lo -> hi
};

}  // namespace

EdgeReport check_edges(const std::vector<std::array<uint32_t, 3>>& tris) {
    std::vector<Edge> edges;
    edges.reserve(tris.size() * 3);
    for (const auto& t : tris)
        for (int i = 0; i < 3; ++i) {
            uint32_t a = t[i], b = t[(i + 1) % 3];
            edges.push_back({std::min(a, b), std::max(a, b), a < b});
        }
    std::sort(edges.begin(), edges.end(),
              [](const Edge& x, const Edge& y) { return std::tie(x.lo, x.hi) < std::tie(y.lo, y.hi); });
    EdgeReport r;
    for (size_t i = 0; i < edges.size();) {
        size_t j = i, forward = 0;
        while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) forward += edges[j++].forward;
        size_t n = j - i;
        if (n == 1) ++r.boundary;
        else if (n > 2) ++r.nonmanifold;
        else if (forward != 1) ++r.misoriented;
        i = j;
    }
    return r;
}

PolyhedronShape make_polyhedron(const std::vector<Vec3>& points, const PolyhedronFaces& faces) {
    PolyhedronShape out;
    auto warn = [&](std::string m) { out.warnings.push_back(std::move(m)); };

    // Repeated consecutive indices add no area; a face left with < 3 corners is dropped.
    std::vector<uint32_t> corners, starts{0}, face;
    size_t dropped = 0;
    size_t face_count = faces.starts.empty() ? 0 : faces.starts.size() - 1;
    for (size_t f = 0; f < face_count; ++f) {
        face.clear();
        for (uint32_t k = faces.starts[f]; k < faces.starts[f + 1]; ++k)
            if (face.empty() || face.back() != faces.indices[k]) face.push_back(faces.indices[k]);
        while (face.size() > 1 && face.front() == face.back()) face.pop_back();
        if (face.size() < 3) {
            ++dropped;
            continue;
        }
        corners.insert(corners.end(), face.begin(), face.end());
        starts.push_back(uint32_t(corners.size()));
    }
    if (dropped) warn("ignoring " + std::to_string(dropped) + " face(s) with fewer than 3 distinct points");
    if (corners.empty()) {
        warn("polyhedron has no faces; it is empty");
        return out;
    }

    // Only points some face uses take part: a stray point must not widen bounds or hulls.
    std::vector<uint32_t> remap(points.size(), kNoIndex);
    std::vector<Vec3> verts;
    for (uint32_t& c : corners) {
        if (remap[c] == kNoIndex) {
            remap[c] = uint32_t(verts.size());
            verts.push_back(points[c]);
        }
        c = remap[c];
    }
    Box box;
    double max_abs = 0;
    for (const Vec3& v : verts) {
        box.expand(v);
        max_abs = std::max({max_abs, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    }
    const double diag = box.diagonal();
    const double tol = kPlaneTolerance * (diag + max_abs);

    // A planar convex face is fanned (any triangulation covers it; the facets of OpenSCAD's own
    // primitives keep the triangles the ground truth pins). Any other face gets OpenSCAD's
    // triangles: on a face that is not planar they are the surface itself.
    std::vector<std::array<uint32_t, 3>> tris;
    for (size_t f = 0; f + 1 < starts.size(); ++f) {
        const uint32_t* face_corners = corners.data() + starts[f];
        const size_t n = starts[f + 1] - starts[f];
        if (n > 3 && !planar_convex(verts, face_corners, n, tol)) {
            triangulate_face_openscad(verts, face_corners, n, tris);
            continue;
        }
        for (uint32_t k = starts[f] + 1; k + 1 < starts[f + 1]; ++k)
            tris.push_back({corners[starts[f]], corners[k], corners[k + 1]});
    }

    // OpenSCAD wants faces clockwise seen from outside, but files in the other convention abound;
    // the sign of the enclosed volume says which one this file uses.
    const Vec3 c = box.center();
    // "No volume" is judged against the terms' own sizes (cancellation), not the box's diagonal
    // cubed: NopSCADlib clips with slabs of 54 x 37 x 2e10, whose true volume is 1e-5 of that.
    double volume = 0, magnitude = 0;
    for (const auto& t : tris) {
        const double term = dot(verts[t[0]] - c, cross(verts[t[1]] - c, verts[t[2]] - c));
        volume += term;
        magnitude += std::fabs(term);
    }
    volume /= 6;
    magnitude /= 6;
    if (!(std::fabs(volume) > 1e-9 * magnitude)) {
        warn("polyhedron encloses no volume; it is empty");
        return out;
    }
    const bool flip = volume < 0;
    if (flip)
        for (auto& t : tris) std::swap(t[1], t[2]);

    EdgeReport edges = check_edges(tris);
    if (!edges.closed())
        warn("polyhedron is not closed (" + std::to_string(edges.boundary) + " edge(s) used once, " +
             std::to_string(edges.nonmanifold) + " used more than twice)");
    if (edges.misoriented)
        warn("polyhedron faces are not consistently oriented (" + std::to_string(edges.misoriented) +
             " edge(s) traversed twice in the same direction)");

    // Convex iff every face is planar and no vertex lies outside any face plane. Only a closed,
    // consistent surface bounds the intersection of its face half-spaces.
    bool convex = edges.closed() && edges.misoriented == 0 &&
                  double(starts.size() - 1) * double(verts.size()) <= kConvexTestBudget;
    std::vector<Plane> planes;
    for (size_t f = 0; convex && f + 1 < starts.size(); ++f) {
        const Vec3 p0 = verts[corners[starts[f]]];
        Vec3 n;  // Newell: twice the area times the unit normal, robust for any planar polygon
        for (uint32_t k = starts[f] + 1; k + 1 < starts[f + 1]; ++k)
            n = n + cross(verts[corners[k]] - p0, verts[corners[k + 1]] - p0);
        if (flip) n = -n;
        double len = length(n);
        if (!(len > 1e-12 * diag * diag)) continue;  // no area: bounds nothing
        n = n / len;
        double d = 0;
        for (uint32_t k = starts[f]; k < starts[f + 1]; ++k) d += dot(n, verts[corners[k]]);
        d /= double(starts[f + 1] - starts[f]);
        for (uint32_t k = starts[f]; convex && k < starts[f + 1]; ++k)
            convex = std::fabs(dot(n, verts[corners[k]]) - d) <= tol;
        for (size_t v = 0; convex && v < verts.size(); ++v) convex = dot(n, verts[v]) - d <= tol;
        planes.push_back({n, d});
    }

    if (convex && planes.size() >= 4) {
        // Faces split into several polygons give the same plane more than once. Equal keys are
        // merged; a near-duplicate that quantizes apart only costs one redundant half-space.
        std::vector<std::pair<std::array<long long, 4>, uint32_t>> keys;
        for (uint32_t i = 0; i < planes.size(); ++i) {
            const Plane& p = planes[i];
            keys.push_back({{std::llround(p.normal.x * 1e6), std::llround(p.normal.y * 1e6),
                             std::llround(p.normal.z * 1e6), std::llround(p.offset / tol)},
                            i});
        }
        std::sort(keys.begin(), keys.end());
        for (size_t i = 0; i < keys.size(); ++i)
            if (i == 0 || keys[i].first != keys[i - 1].first) out.convex.planes.push_back(planes[keys[i].second]);
        out.convex.vertices = std::move(verts);
        out.convex.triangles = std::move(tris);
        out.kind = PolyhedronShape::Kind::Convex;
        return out;
    }
    out.mesh.vertices = std::move(verts);
    out.mesh.triangles = std::move(tris);
    out.kind = PolyhedronShape::Kind::Mesh;
    return out;
}

}  // namespace csgray::geometry
