#include "geometry/smooth_tessellation.h"

#include <algorithm>
#include <cmath>

#include "geometry/unit_shapes.h"

namespace csgray::geometry {

int chord_segments(double r, double e, int minimum) {
    if (!(r > e)) return minimum;
    double n = std::ceil(M_PI / std::acos(1 - e / r));
    return std::max(minimum, int(std::min(n, 1e5)));
}

// A triangle inscribed in the unit sphere is at most 1 - sqrt(1 - rho^2) from it (rho its
// circumradius); with steps of delta in both angles rho stays under sin(delta / sqrt(2)), so
// delta = sqrt(2) acos(1 - e) keeps the error within e.
TriangleMesh smooth_unit_sphere(double e) {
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

// The side's chords sag by at most r (1 - cos(pi / n)) <= 1 - cos(pi / n) in the local frame.
TriangleMesh smooth_unit_cone(double r0, double r1, double e) { return unit_cone(r0, r1, chord_segments(1, e, 8)); }

TriangleMesh smooth_unit_torus(double minor, double e) {
    const double half = 0.5 * e;
    minor = std::min(minor, 1 - std::min(half, 1e-6));
    return unit_torus(chord_segments(1 + minor, half, 8), chord_segments(minor, half, 6), minor);
}

}  // namespace csgray::geometry
