#include "geometry/unit_shapes.h"

#include <cmath>

namespace csgray::geometry {

std::array<Vec3, 8> unit_box_corners() {
    std::array<Vec3, 8> c;
    for (int i = 0; i < 8; ++i) c[size_t(i)] = kUnitBox.corner(i);
    return c;
}

TriangleMesh unit_box_mesh() {
    TriangleMesh m;
    const std::array<Vec3, 8> corners = unit_box_corners();
    m.vertices.assign(corners.begin(), corners.end());
    for (const auto& q : kUnitBoxQuads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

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

TriangleMesh unit_torus(int sweep, int circle, double minor, double start) {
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

}  // namespace csgray::geometry
