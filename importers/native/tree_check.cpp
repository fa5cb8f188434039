#include "importers/native/tree_check.h"

#include <cmath>
#include <vector>

namespace csgray::native {

namespace {

bool finite(double x) { return std::isfinite(x); }

TreeIssue issue(TreePart part, size_t index, size_t sub, std::string message) {
    return TreeIssue{part, index, sub, std::move(message)};
}

std::optional<TreeIssue> check_one_primitive(const Tree& tree, size_t i) {
    const Primitive& p = tree.primitives[i];
    auto bad = [&](std::string m) { return issue(TreePart::Primitive, i, 0, "primitive " + std::to_string(i) + ": " + m); };
    if (uint32_t(p.kind) > uint32_t(PrimitiveKind::Torus)) return bad("unknown kind " + std::to_string(uint32_t(p.kind)));
    if (!p.transform.finite()) return bad("transform is not finite");
    if (!finite(p.cone_r0) || !finite(p.cone_r1)) return bad("cone radii are not finite");
    if (p.kind == PrimitiveKind::Cone &&
        !(p.cone_r0 >= 0 && p.cone_r0 <= 1 && p.cone_r1 >= 0 && p.cone_r1 <= 1 && (p.cone_r0 == 1 || p.cone_r1 == 1)))
        return bad("cone radii must lie in [0, 1] with at least one equal to 1");
    if (!finite(p.torus_minor)) return bad("torus tube radius is not finite");
    // Above 1 the tube would pass through the axis and the solid would overlap itself.
    if (p.kind == PrimitiveKind::Torus && !(p.torus_minor > 0 && p.torus_minor <= 1))
        return bad("torus tube radius must lie in (0, 1]");
    if (p.kind == PrimitiveKind::ConvexPolyhedron) {
        if (p.shape >= tree.polyhedra.size())
            return bad("polyhedron " + std::to_string(p.shape) + " does not exist (there are " +
                       std::to_string(tree.polyhedra.size()) + ")");
    } else if (p.kind == PrimitiveKind::Mesh) {
        if (p.shape >= tree.meshes.size())
            return bad("mesh " + std::to_string(p.shape) + " does not exist (there are " + std::to_string(tree.meshes.size()) + ")");
    } else if (p.shape != kNoIndex) {
        return bad(std::string("a ") + to_string(p.kind) + " has no shape index");
    }
    for (float c : {p.color.r, p.color.g, p.color.b, p.color.a})
        if (!(c >= 0 && c <= 1)) return bad("colour channels must lie in [0, 1]");
    if (p.where.line < 0 || p.where.column < 0) return bad("negative line or column");
    return std::nullopt;
}

std::optional<TreeIssue> check_shapes(const Tree& tree) {
    for (size_t s = 0; s < tree.polyhedra.size(); ++s) {
        const ConvexPolyhedron& poly = tree.polyhedra[s];
        for (size_t j = 0; j < poly.planes.size(); ++j) {
            const Plane& pl = poly.planes[j];
            if (!is_finite(pl.normal) || !finite(pl.offset))
                return issue(TreePart::PolyhedronPlane, s, j, "polyhedron " + std::to_string(s) + " plane " + std::to_string(j) + " is not finite");
            if (std::fabs(length(pl.normal) - 1) > 1e-6)
                return issue(TreePart::PolyhedronPlane, s, j, "polyhedron " + std::to_string(s) + " plane " + std::to_string(j) + " normal is not unit length");
        }
        for (size_t j = 0; j < poly.vertices.size(); ++j)
            if (!is_finite(poly.vertices[j]))
                return issue(TreePart::PolyhedronVertex, s, j, "polyhedron " + std::to_string(s) + " vertex " + std::to_string(j) + " is not finite");
    }
    for (size_t s = 0; s < tree.meshes.size(); ++s) {
        const TriangleMesh& mesh = tree.meshes[s];
        for (size_t j = 0; j < mesh.vertices.size(); ++j)
            if (!is_finite(mesh.vertices[j]))
                return issue(TreePart::MeshVertex, s, j, "mesh " + std::to_string(s) + " vertex " + std::to_string(j) + " is not finite");
        for (size_t j = 0; j < mesh.triangles.size(); ++j)
            for (uint32_t v : mesh.triangles[j])
                if (v >= mesh.vertices.size())
                    return issue(TreePart::MeshTriangle, s, j, "mesh " + std::to_string(s) + " triangle " + std::to_string(j) + " refers to vertex " +
                                                             std::to_string(v) + ", but there are " + std::to_string(mesh.vertices.size()));
    }
    return std::nullopt;
}

// One parent per node and a root without one leave only cycles apart from the root's tree; the
// walk from the root finds those as the nodes it never reaches.
std::optional<TreeIssue> check_structure(const Tree& tree) {
    const size_t n = tree.nodes.size();
    if (tree.root == kNoIndex) {
        if (n != 0) return issue(TreePart::Root, 0, 0, "an empty model (no root) must have no nodes, but there are " + std::to_string(n));
        return std::nullopt;
    }
    if (tree.root >= n)
        return issue(TreePart::Root, 0, 0, "root " + std::to_string(tree.root) + " is not a node (there are " + std::to_string(n) + ")");
    std::vector<uint32_t> parent(n, kNoIndex);
    for (size_t i = 0; i < n; ++i) {
        const TreeNode& node = tree.nodes[i];
        // Only built when there is something to report: this loop runs once per node.
        auto name_of = [i] { return "node " + std::to_string(i); };
        if (uint32_t(node.kind) > uint32_t(NodeKind::Difference))
            return issue(TreePart::Node, i, 0, name_of() + ": unknown kind " + std::to_string(uint32_t(node.kind)));
        if (node.kind == NodeKind::Leaf) {
            if (!node.children.empty()) return issue(TreePart::Node, i, 0, name_of() + ": a leaf has no children");
            if (node.primitive >= tree.primitives.size())
                return issue(TreePart::Node, i, 0, name_of() + ": primitive " + std::to_string(node.primitive) + " does not exist (there are " +
                                                     std::to_string(tree.primitives.size()) + ")");
            continue;
        }
        if (node.primitive != kNoIndex) return issue(TreePart::Node, i, 0, name_of() + ": an operation has no primitive");
        if (node.children.empty()) return issue(TreePart::Node, i, 0, name_of() + ": an operation needs at least one child");
        for (size_t k = 0; k < node.children.size(); ++k) {
            uint32_t c = node.children[k];
            if (c >= n)
                return issue(TreePart::Child, i, k, name_of() + " child " + std::to_string(k) + " is node " + std::to_string(c) +
                                                        ", but there are " + std::to_string(n));
            if (c == tree.root) return issue(TreePart::Child, i, k, name_of() + " child " + std::to_string(k) + " is the root (a cycle)");
            if (parent[c] != kNoIndex)
                return issue(TreePart::Child, i, k, name_of() + " child " + std::to_string(k) + ": node " + std::to_string(c) +
                                                        " already has parent " + std::to_string(parent[c]) + " (shared or a cycle)");
            parent[c] = uint32_t(i);
        }
    }
    size_t reached = 0;
    std::vector<uint32_t> stack{tree.root};
    while (!stack.empty()) {
        uint32_t v = stack.back();
        stack.pop_back();
        ++reached;
        for (uint32_t c : tree.nodes[v].children) stack.push_back(c);
    }
    if (reached != n) {
        for (size_t i = 0; i < n; ++i)
            if (parent[i] == kNoIndex && i != tree.root)
                return issue(TreePart::Node, i, 0, "node " + std::to_string(i) + " is not reachable from the root " + std::to_string(tree.root));
        // Every node has a parent, yet some are not reached: they hang in a cycle.
        std::vector<char> seen(n, 0);
        stack.assign(1, tree.root);
        while (!stack.empty()) {
            uint32_t v = stack.back();
            stack.pop_back();
            seen[v] = 1;
            for (uint32_t c : tree.nodes[v].children) stack.push_back(c);
        }
        for (size_t i = 0; i < n; ++i)
            if (!seen[i]) return issue(TreePart::Node, i, 0, "node " + std::to_string(i) + " is in a cycle, not reachable from the root");
    }
    return std::nullopt;
}

}  // namespace

std::optional<TreeIssue> check_primitive(const Tree& tree, size_t index) { return check_one_primitive(tree, index); }

std::optional<TreeIssue> check_all_but_primitives(const Tree& tree) {
    if (auto s = check_structure(tree)) return s;
    return check_shapes(tree);
}

std::optional<TreeIssue> check_tree(const Tree& tree) {
    if (auto s = check_structure(tree)) return s;
    for (size_t i = 0; i < tree.primitives.size(); ++i)
        if (auto p = check_one_primitive(tree, i)) return p;
    return check_shapes(tree);
}

}  // namespace csgray::native
