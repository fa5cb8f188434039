#include "geometry/openscad_facets.h"

#include <cmath>
#include <initializer_list>

#include "geometry/unit_shapes.h"

namespace csgray::geometry {

namespace {

// The circle of OpenSCAD's generate_circle: `fragments` points from angle 0, counter-clockwise.
void add_circle(std::vector<Vec3>& points, double r, double z, int fragments) {
    for (int i = 0; i < fragments; ++i) {
        double phi = (M_PI * 2 * i) / fragments;
        points.push_back({r * std::cos(phi), r * std::sin(phi), z});
    }
}

void add_face(PolyhedronFaces& faces, std::initializer_list<uint32_t> corners) {
    if (faces.starts.empty()) faces.starts.push_back(0);
    faces.indices.insert(faces.indices.end(), corners);
    faces.starts.push_back(uint32_t(faces.indices.size()));
}

// A ring of `n` points from `first`, as one face, counter-clockwise (up) or reversed.
void add_ring_face(PolyhedronFaces& faces, uint32_t first, int n, bool up) {
    if (faces.starts.empty()) faces.starts.push_back(0);
    for (int i = 0; i < n; ++i) faces.indices.push_back(first + uint32_t(up ? i : n - 1 - i));
    faces.starts.push_back(uint32_t(faces.indices.size()));
}

}  // namespace

int openscad_fragments(double r, double fn, double fs, double fa) {
    constexpr double kGridFine = 0.00000095367431640625;  // 2^-20
    constexpr double kMinimum = 0.01;                     // F_MINIMUM
    if (fs < kMinimum) fs = kMinimum;
    if (fa < kMinimum) fa = kMinimum;
    if (r < kGridFine || std::isinf(fn) || std::isnan(fn)) return 3;
    // Clamped before the cast (a double beyond int's range is undefined behaviour); any count
    // this large is refused by the triangle limit anyway.
    constexpr double kMaxFragments = 1 << 30;
    if (fn > 0.0) return static_cast<int>(std::fmin(fn >= 3 ? fn : 3, kMaxFragments));
    return static_cast<int>(std::fmin(std::ceil(std::fmax(std::fmin(360.0 / fa, r * 2 * M_PI / fs), 5)), kMaxFragments));
}

int openscad_sphere_rings(int fragments) { return (fragments + 1) / 2; }

Facets openscad_sphere(double r, int fragments) {
    const int rings = openscad_sphere_rings(fragments);
    Facets out;
    for (int i = 0; i < rings; ++i) {
        double phi = (M_PI * (i + 0.5)) / rings;
        add_circle(out.points, r * std::sin(phi), r * std::cos(phi), fragments);
    }
    const uint32_t n = uint32_t(fragments);
    add_ring_face(out.faces, 0, fragments, true);
    for (uint32_t i = 0; i + 1 < uint32_t(rings); ++i)
        for (uint32_t j = 0; j < n; ++j) {
            uint32_t k = (j + 1) % n;
            add_face(out.faces, {i * n + j, (i + 1) * n + j, (i + 1) * n + k, i * n + k});
        }
    add_ring_face(out.faces, uint32_t(rings - 1) * n, fragments, false);
    return out;
}

Facets openscad_cylinder(double r1, double r2, double z1, double z2, int fragments) {
    const uint32_t n = uint32_t(fragments);
    Facets out;
    std::vector<Vec3>& points = out.points;
    if (r1 > 0) add_circle(points, r1, z1, fragments);
    else points.push_back({0, 0, z1});
    const uint32_t top = uint32_t(points.size());
    if (r2 > 0) add_circle(points, r2, z2, fragments);
    else points.push_back({0, 0, z2});
    for (uint32_t j = 0; j < n; ++j) {
        uint32_t k = (j + 1) % n;
        if (r1 > 0 && r2 > 0) add_face(out.faces, {j, k, top + k, top + j});
        else if (r1 > 0) add_face(out.faces, {j, k, top});
        else add_face(out.faces, {0, top + k, top + j});
    }
    if (r1 > 0) add_ring_face(out.faces, 0, fragments, false);
    if (r2 > 0) add_ring_face(out.faces, top, fragments, true);
    return out;
}

TorusFragments openscad_torus_fragments(double major, double minor, double fn, double fs, double fa) {
    return {openscad_fragments(major + minor, fn, fs, fa), openscad_fragments(minor, fn, fs, fa)};
}

TriangleMesh openscad_unit_torus(const TorusFragments& fragments, double minor) {
    return unit_torus(fragments.sweep, fragments.circle, minor, M_PI);
}

}  // namespace csgray::geometry
