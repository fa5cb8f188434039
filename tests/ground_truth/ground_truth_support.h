// Checks shared by the ground-truth tests: closedness by edge pairing, and small trees.
#pragma once
#include <map>
#include <utility>

#include "core/tree.h"

namespace csgray::test {

// Every directed edge appears once and its reverse once: closed, consistently oriented.
inline bool closed_and_oriented(const TriangleMesh& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) ++edges[{t[size_t(k)], t[size_t((k + 1) % 3)]}];
    for (const auto& [e, count] : edges) {
        if (count != 1) return false;
        auto it = edges.find({e.second, e.first});
        if (it == edges.end() || it->second != 1) return false;
    }
    return !m.triangles.empty();
}

inline double mesh_volume(const TriangleMesh& m) {
    double v = 0;
    for (const auto& t : m.triangles) v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
    return v / 6;
}

inline Primitive make_leaf(PrimitiveKind kind, const Affine& transform, uint32_t index) {
    Primitive p;
    p.kind = kind;
    p.transform = transform;
    p.input_index = index;
    p.where.object = "leaf" + std::to_string(index);
    return p;
}

// op(leaf a, leaf b) as a tree.
inline Tree two_leaves(NodeKind op, const Primitive& a, const Primitive& b) {
    Tree t;
    uint32_t x = t.add_leaf(a), y = t.add_leaf(b);
    t.root = t.add_operation(op, {x, y});
    return t;
}

}  // namespace csgray::test
