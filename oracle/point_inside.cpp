#include "oracle/point_inside.h"

#include <cmath>

#include "oracle/torus_line.h"
#include "oracle/triangle_line.h"

namespace csgray::oracle {

namespace {

Vec3 xyz(const kernel::vec4& v) {
    return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

// Directions with no special relation to the axes or to each other, so a probe from a point
// that tests meshes commonly contain (grid points, cube centres) does not run along an edge or
// through a vertex; if one does, the next direction is tried.
constexpr Vec3 kProbes[] = {
    {0.5773502691896258, 0.6172133998483676, 0.5345224838248488},
    {-0.3141592653589793, 0.8414709848078965, 0.4395486500790567},
    {0.7071067811865476, -0.2718281828459045, 0.6532814824381883},
    {-0.6180339887498949, -0.5590169943749475, 0.5527864045000421},
    {0.1234567890123457, 0.3819660112501051, -0.9160797830996160},
};

// Barycentric margin (relative, so scale-free) inside which a probe hit is too close to an edge
// or vertex to count with confidence; likewise the cosine below which it grazes the plane.
constexpr double kEdgeMargin = 1e-9;
constexpr double kGrazeCosine = 1e-9;

}  // namespace

bool mesh_contains(const FlatScene& scene, const kernel::CsgPrimitive& prim, Vec3 p) {
    uint32_t first = prim.shape.y, count = prim.shape.z;
    bool parity = false;
    for (Vec3 probe : kProbes) {
        Vec3 dir = normalize(probe);
        parity = false;
        bool ambiguous = false;
        for (uint32_t i = first; i < first + count && !ambiguous; ++i) {
            const kernel::uvec4& tri = scene.triangles[i];
            TriangleLine tl = triangle_line(xyz(scene.vertices[tri.x]), xyz(scene.vertices[tri.y]),
                                            xyz(scene.vertices[tri.z]), p, dir);
            if (tl.parallel || !(tl.t > 0)) continue;
            double w = 1 - tl.u - tl.v;
            double nearest = std::fmin(w, std::fmin(tl.u, tl.v));
            if (nearest < -kEdgeMargin) continue;
            double n_len = length(tl.normal);
            if (nearest <= kEdgeMargin || std::fabs(dot(tl.normal, dir)) <= kGrazeCosine * n_len) {
                ambiguous = true;
                break;
            }
            parity = !parity;
        }
        if (!ambiguous) return parity;
    }
    return parity;  // every probe was unlucky: the last count is as good as any
}

bool primitive_contains(const FlatScene& scene, uint32_t primitive, Vec3 p) {
    const kernel::CsgPrimitive& prim = scene.primitives[primitive];
    switch (prim.info.x) {
        case CSG_PRIM_BOX:
            return p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1 && p.z >= 0 && p.z <= 1;
        case CSG_PRIM_SPHERE: return dot(p, p) <= 1;
        case CSG_PRIM_CONE: {
            if (!(p.z >= 0 && p.z <= 1)) return false;
            double r0 = prim.params.x, r1 = prim.params.y;
            double r = r0 + (r1 - r0) * p.z;
            return p.x * p.x + p.y * p.y <= r * r;
        }
        case CSG_PRIM_CONVEX:
            for (uint32_t i = prim.shape.x; i < prim.shape.x + prim.shape.y; ++i)
                if (dot(xyz(scene.planes[i]), p) > static_cast<double>(scene.planes[i].w)) return false;
            return true;
        case CSG_PRIM_MESH: return mesh_contains(scene, prim, p);
        case CSG_PRIM_TORUS: return torus_contains(prim.params.x, p);
        default: return false;
    }
}

}  // namespace csgray::oracle
