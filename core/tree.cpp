#include "core/tree.h"

#include <cmath>

namespace csgray {

const char* to_string(PrimitiveKind kind) {
    switch (kind) {
        case PrimitiveKind::Box: return "box";
        case PrimitiveKind::Sphere: return "sphere";
        case PrimitiveKind::Cone: return "cone";
        case PrimitiveKind::ConvexPolyhedron: return "convex polyhedron";
        case PrimitiveKind::Mesh: return "mesh";
        case PrimitiveKind::Torus: return "torus";
    }
    return "?";
}

const char* to_string(NodeKind kind) {
    switch (kind) {
        case NodeKind::Leaf: return "leaf";
        case NodeKind::Union: return "union";
        case NodeKind::Intersection: return "intersection";
        case NodeKind::Difference: return "difference";
    }
    return "?";
}

uint32_t Tree::add_leaf(Primitive p) {
    primitives.push_back(std::move(p));
    TreeNode n;
    n.kind = NodeKind::Leaf;
    n.primitive = uint32_t(primitives.size() - 1);
    nodes.push_back(std::move(n));
    return uint32_t(nodes.size() - 1);
}

uint32_t Tree::add_operation(NodeKind kind, std::vector<uint32_t> children) {
    TreeNode n;
    n.kind = kind;
    n.children = std::move(children);
    nodes.push_back(std::move(n));
    return uint32_t(nodes.size() - 1);
}

namespace {

// Bounds of a disc of radius r in the local plane z = const, mapped by A: along world axis i the
// disc extends r * |row i of A restricted to x, y|.
void expand_by_disc(Box& box, const Affine& a, double z, double r) {
    Vec3 c = a.point({0, 0, z});
    Vec3 e;
    for (int i = 0; i < 3; ++i) e[i] = r * std::hypot(a.m[i][0], a.m[i][1]);
    box.expand(c - e);
    box.expand(c + e);
}

}  // namespace

Box primitive_bounds(const Tree& tree, const Primitive& p) {
    Box box;
    const Affine& a = p.transform;
    switch (p.kind) {
        case PrimitiveKind::Box:
            box = transformed(a, kUnitBox);
            break;
        case PrimitiveKind::Sphere: {
            // The image of the unit ball extends |row i of A| along axis i.
            Vec3 c = a.point({0, 0, 0});
            Vec3 e;
            for (int i = 0; i < 3; ++i) e[i] = std::sqrt(a.m[i][0] * a.m[i][0] + a.m[i][1] * a.m[i][1] + a.m[i][2] * a.m[i][2]);
            box.expand(c - e);
            box.expand(c + e);
            break;
        }
        case PrimitiveKind::Cone:
            // A frustum is the convex hull of its two end discs.
            expand_by_disc(box, a, 0, p.cone_r0);
            expand_by_disc(box, a, 1, p.cone_r1);
            break;
        case PrimitiveKind::ConvexPolyhedron:
            for (const Vec3& v : tree.polyhedra[p.shape].vertices) box.expand(a.point(v));
            break;
        case PrimitiveKind::Mesh:
            for (const Vec3& v : tree.meshes[p.shape].vertices) box.expand(a.point(v));
            break;
        case PrimitiveKind::Torus: {
            // The torus is the Minkowski sum of the unit circle in z = 0 and a ball of radius m,
            // so its image extends (circle's extent + ball's extent) along each axis: exact.
            Vec3 c = a.point({0, 0, 0});
            Vec3 e;
            for (int i = 0; i < 3; ++i)
                e[i] = std::hypot(a.m[i][0], a.m[i][1]) +
                       p.torus_minor * std::sqrt(a.m[i][0] * a.m[i][0] + a.m[i][1] * a.m[i][1] + a.m[i][2] * a.m[i][2]);
            box.expand(c - e);
            box.expand(c + e);
            break;
        }
    }
    return box;
}

}  // namespace csgray
