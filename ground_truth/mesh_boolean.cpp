#include "ground_truth/mesh_boolean.h"

#include <utility>

#include "ground_truth/exact_mesh.h"

namespace csgray::ground_truth {

Status mesh_boolean(NodeKind op, const std::vector<std::vector<TriangleMesh>>& children, TriangleMesh& out) {
    out = TriangleMesh{};
    ExactMesh result;
    for (size_t c = 0; c < children.size(); ++c) {
        ExactMesh operand;
        for (const TriangleMesh& part : children[c]) {
            ExactMesh m;
            // Checked for self-intersections: corefinement of a self-intersecting operand is
            // undefined (and, tried on GEB.scad's extruded letters, ran minutes where openscad's
            // Nef polyhedra take seconds), so such a boolean goes to openscad.
            Status st = ExactMesh::from_triangles(part, 0, {}, true, m);
            if (!st.ok) return st;
            st = operand.combine(NodeKind::Union, std::move(m));
            if (!st.ok) return st;
        }
        if (c == 0) {
            if (op != NodeKind::Union && operand.empty()) return Status::success();
            result = std::move(operand);
            continue;
        }
        if (op == NodeKind::Intersection && operand.empty()) return Status::success();
        Status st = result.combine(op, std::move(operand));
        if (!st.ok) return st;
    }
    std::vector<int32_t> face_leaf;
    result.to_triangles(out, face_leaf);
    return Status::success();
}

}  // namespace csgray::ground_truth
