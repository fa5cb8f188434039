#include "core/flatten.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "core/color_scheme.h"
#include "core/convex_faces.h"
#include "core/mesh_bvh.h"

namespace csgray {

namespace {

uint32_t add_binary(BinaryTree& bin, NodeKind kind, uint32_t left, uint32_t right) {
    const Box& lb = bin.nodes[left].box;
    const Box& rb = bin.nodes[right].box;
    // A cutter whose box misses the base's removes nothing.
    if (kind == NodeKind::Difference && overlap(lb, rb).empty()) return left;
    Box box = kind == NodeKind::Union ? merge(lb, rb) : kind == NodeKind::Intersection ? overlap(lb, rb) : lb;
    if (box.empty()) return kNoIndex;  // only an intersection of disjoint boxes gets here
    bin.nodes.push_back({kind, left, right, kNoIndex, box});
    return uint32_t(bin.nodes.size() - 1);
}

// OpenSCAD's fold over children, skipping or propagating empties the way its evaluator does.
uint32_t combine(BinaryTree& bin, NodeKind kind, const std::vector<uint32_t>& children) {
    uint32_t acc = kNoIndex;
    for (size_t i = 0; i < children.size(); ++i) {
        uint32_t c = children[i];
        if (c == kNoIndex) {
            if (kind == NodeKind::Intersection) return kNoIndex;
            if (kind == NodeKind::Difference && i == 0) return kNoIndex;
            continue;
        }
        if (acc == kNoIndex) {
            acc = c;
            continue;
        }
        acc = add_binary(bin, kind, acc, c);
        if (acc == kNoIndex && kind != NodeKind::Union) return kNoIndex;
    }
    return acc;
}

}  // namespace

BinaryTree binarize(const Tree& tree, const FlattenOptions& options) {
    BinaryTree bin;
    if (tree.empty()) return bin;
    // A leaf per primitive and fewer operations than leaves: reserved once, as growing by
    // doubling copies and faults in the array about twice over (a million-primitive scene).
    bin.nodes.reserve(2 * tree.primitives.size());
    std::vector<uint32_t> result(tree.nodes.size(), kNoIndex);
    // Explicit post-order: (tree node, next child to visit).
    std::vector<std::pair<uint32_t, uint32_t>> stack{{tree.root, 0}};
    std::vector<uint32_t> child_results;
    while (!stack.empty()) {
        auto& [index, cursor] = stack.back();
        const TreeNode& node = tree.nodes[index];
        if (node.kind != NodeKind::Leaf && cursor < node.children.size()) {
            uint32_t child = node.children[cursor++];
            stack.push_back({child, 0});
            continue;
        }
        uint32_t out = kNoIndex;
        if (node.kind == NodeKind::Leaf) {
            const Primitive& p = tree.primitives[node.primitive];
            if (is_invertible(p.transform)) {
                Box box = primitive_bounds(tree, p);
                if (!box.empty() && is_finite(box.min) && is_finite(box.max)) {
                    bin.nodes.push_back({NodeKind::Leaf, kNoIndex, kNoIndex, node.primitive, box});
                    out = uint32_t(bin.nodes.size() - 1);
                }
            }
        } else {
            child_results.clear();
            for (uint32_t c : node.children) child_results.push_back(result[c]);
            out = combine(bin, node.kind, child_results);
        }
        result[index] = out;
        stack.pop_back();
    }
    bin.root = result[tree.root];
    const TreeNode& root = tree.nodes[tree.root];
    if (options.root_operands_as_objects) {
        if (root.kind == NodeKind::Union)
            for (uint32_t c : root.children) bin.objects.push_back(result[c]);
        else
            bin.objects.push_back(bin.root);
    }
    return bin;
}

namespace {

// Float storage of a box, rounded outward and padded: the tracers test rays against these
// boxes but intersect primitives through float-rounded inverse matrices, whose surfaces may sit
// a few ulps outside the exact double box.
void store_box(const Box& b, kernel::vec4& lo, kernel::vec4& hi) {
    Vec3 e = b.extent();
    double mag = std::max({std::fabs(b.min.x), std::fabs(b.min.y), std::fabs(b.min.z), std::fabs(b.max.x),
                           std::fabs(b.max.y), std::fabs(b.max.z)});
    double pad = 1e-5 * (std::max({e.x, e.y, e.z}) + mag) + 1e-30;
    lo = {round_down(b.min.x - pad), round_down(b.min.y - pad), round_down(b.min.z - pad), 0};
    hi = {round_up(b.max.x + pad), round_up(b.max.y + pad), round_up(b.max.z + pad), 0};
}

// Above this many planes a convex polyhedron is traced as a mesh. Measured on the 2-core machine
// (640x480, faceted plates minus 25 solids): prisms of 18-98 planes trace faster as planes;
// spheres of 72 and 128 planes break even, of 288 and 512 planes trace 1.6x and 2.3x faster as
// meshes.
constexpr size_t kMaxPlanesTracedAsPlanes = 192;

struct MeshSlot {
    uint32_t bvh_root, first_triangle, count;
    uint32_t first_color = kNoIndex;  // into FlatScene::triangle_colors; kNoIndex: none
};

// Per primitive of `tree`: CSG_PRIM_FLAG_CUT when it lies on the subtracted side of an odd number
// of differences on its path from the root, so its surface shows in the result with the normal
// flipped (OpenCSG's subtracted primitives, which OpenSCAD's preview paints in the cut colour).
// Taken from the tree as written: optimized binary forms need not keep differences.
}  // namespace

std::vector<uint8_t> cut_primitives(const Tree& tree) {
    std::vector<uint8_t> cut(tree.primitives.size(), 0);
    if (tree.empty()) return cut;
    std::vector<std::pair<uint32_t, uint8_t>> stack{{tree.root, 0}};
    while (!stack.empty()) {
        auto [index, parity] = stack.back();
        stack.pop_back();
        const TreeNode& node = tree.nodes[index];
        if (node.kind == NodeKind::Leaf) {
            if (node.primitive < cut.size()) cut[node.primitive] = parity;
            continue;
        }
        for (size_t i = 0; i < node.children.size(); ++i)
            stack.push_back({node.children[i], uint8_t(parity ^ (node.kind == NodeKind::Difference && i > 0))});
    }
    return cut;
}

namespace {

kernel::CsgPrimitive make_primitive(const Primitive& p, bool cut) {
    kernel::CsgPrimitive out;
    Affine inv = inverse(p.transform);
    for (int i = 0; i < 3; ++i)
        out.world_to_local[i] = {float(inv.m[i][0]), float(inv.m[i][1]), float(inv.m[i][2]), float(inv.m[i][3])};
    Color c = p.has_color ? p.color : Color{};
    out.color = {c.r, c.g, c.b, c.a};
    out.params = p.kind == PrimitiveKind::Torus ? kernel::vec4{float(p.torus_minor), 0, 0, 0}
                                                : kernel::vec4{float(p.cone_r0), float(p.cone_r1), 0, 0};
    uint32_t flags = (cut ? CSG_PRIM_FLAG_CUT : 0u) | (p.has_color ? CSG_PRIM_FLAG_COLOR : 0u);
    out.info = {uint32_t(p.kind), p.input_index, flags, 0};
    return out;
}

// Appends a mesh's vertices, BVH-ordered triangles and BVH nodes to the scene.
MeshSlot append_mesh(const TriangleMesh& mesh, FlatScene& scene) {
    MeshBvh bvh = build_mesh_bvh(mesh);
    MeshSlot slot{uint32_t(scene.bvh.size()), uint32_t(scene.triangles.size()), uint32_t(mesh.triangles.size())};
    uint32_t vbase = uint32_t(scene.vertices.size());
    for (const Vec3& v : mesh.vertices) scene.vertices.push_back({float(v.x), float(v.y), float(v.z), 0});
    for (uint32_t t : bvh.triangle_order) {
        const auto& tri = mesh.triangles[t];
        // w keeps the triangle's own index: hits report it (RayHit::face), whatever order the
        // BVH put the triangles in.
        scene.triangles.push_back({vbase + tri[0], vbase + tri[1], vbase + tri[2], t});
    }
    if (mesh.triangle_colors.size() == mesh.triangles.size() && !mesh.triangles.empty()) {
        slot.first_color = uint32_t(scene.triangle_colors.size());
        for (const Color& c : mesh.triangle_colors) scene.triangle_colors.push_back({c.r, c.g, c.b, c.a});
    }
    for (kernel::CsgBvhNode n : bvh.nodes) {
        if (n.info.x == 1u) n.info.y += slot.first_triangle;
        else n.info.y += slot.bvh_root, n.info.z += slot.bvh_root;
        scene.bvh.push_back(n);
    }
    return slot;
}

// Points a polyhedron or mesh primitive at its planes or triangles, appending them on first use.
// A convex polyhedron of many planes is traced as the triangle mesh of its faces: the kernel
// clips a ray against every plane, so its cost grows with the face count, where the mesh BVH
// visits a few boxes (see kMaxPlanesTracedAsPlanes).
// The tree keeps the half-spaces; only the tracers' view changes.
void attach_shape(const Tree& tree, const Primitive& p, FlatScene& scene, uint32_t leaf,
                  std::unordered_map<uint32_t, std::pair<uint32_t, uint32_t>>& plane_slots,
                  std::unordered_map<uint32_t, MeshSlot>& mesh_slots,
                  const std::unordered_map<uint32_t, const TriangleMesh*>& polyhedron_meshes,
                  std::unordered_map<uint32_t, MeshSlot>& polyhedron_slots) {
    kernel::CsgPrimitive& out = scene.primitives[leaf];
    if (auto mesh = polyhedron_meshes.find(p.shape); p.kind == PrimitiveKind::ConvexPolyhedron && mesh != polyhedron_meshes.end()) {
        auto it = polyhedron_slots.find(p.shape);
        if (it == polyhedron_slots.end()) it = polyhedron_slots.emplace(p.shape, append_mesh(*mesh->second, scene)).first;
        out.info.x = uint32_t(PrimitiveKind::Mesh);
        out.shape = {it->second.bvh_root, it->second.first_triangle, it->second.count, 0};
        return;
    }
    if (p.kind == PrimitiveKind::ConvexPolyhedron) {
        auto it = plane_slots.find(p.shape);
        if (it == plane_slots.end()) {
            const auto& planes = tree.polyhedra[p.shape].planes;
            std::pair<uint32_t, uint32_t> slot{uint32_t(scene.planes.size()), uint32_t(planes.size())};
            for (const Plane& pl : planes)
                scene.planes.push_back({float(pl.normal.x), float(pl.normal.y), float(pl.normal.z), float(pl.offset)});
            it = plane_slots.emplace(p.shape, slot).first;
        }
        out.shape = {it->second.first, it->second.second, 0, 0};
    } else if (p.kind == PrimitiveKind::Mesh) {
        auto it = mesh_slots.find(p.shape);
        if (it == mesh_slots.end()) it = mesh_slots.emplace(p.shape, append_mesh(tree.meshes[p.shape], scene)).first;
        out.shape = {it->second.bvh_root, it->second.first_triangle, it->second.count, 0};
        if (it->second.first_color != kNoIndex) {
            if (scene.triangle_colors_first.empty()) scene.triangle_colors_first.assign(scene.primitives.size(), kNoIndex);
            scene.triangle_colors_first[leaf] = it->second.first_color;
        }
    }
}

}  // namespace

FlatScene layout(const Tree& tree, const BinaryTree& bin) {
    FlatScene scene;
    if (bin.root == kNoIndex) return scene;
    scene.bounds = bin.nodes[bin.root].box;
    // Two passes so the expensive part runs in parallel: a cheap serial pre-order walk fixes
    // every node's flat index, its right child's and its leaf slot; then each node is written
    // independently (boxes rounded, matrices inverted, provenance copied). For a million
    // primitives the serial single pass with growing arrays was the optimizer's second largest
    // cost. The arrays come out exactly as the single pre-order pass made them.
    struct Slot {
        uint32_t bin_node = kNoIndex;
        uint32_t right = kNoIndex;  // operations: flat index of the right child
        uint32_t leaf = kNoIndex;   // leaves: index into scene.primitives
    };
    std::vector<Slot> slots;
    std::vector<uint32_t> flat_index;
    uint32_t leaves = 0;
    auto walk = [&] {
        slots.reserve(bin.nodes.size());
        flat_index.assign(bin.objects.empty() ? 0 : bin.nodes.size(), kNoIndex);
        struct Item {
            uint32_t bin_node, parent, depth;
            bool is_right;
        };
        std::vector<Item> stack{{bin.root, kNoIndex, 0, false}};
        while (!stack.empty()) {
            Item it = stack.back();
            stack.pop_back();
            const BinaryNode& b = bin.nodes[it.bin_node];
            uint32_t index = uint32_t(slots.size());
            if (!flat_index.empty()) flat_index[it.bin_node] = index;
            // The left child always directly follows its parent; only the right child's index varies.
            if (it.is_right) slots[it.parent].right = index;
            Slot slot{it.bin_node};
            if (b.kind == NodeKind::Leaf) {
                slot.leaf = leaves++;
                scene.height = std::max(scene.height, it.depth);
            } else {
                // Right pushed first so the left subtree is laid out first (pre-order).
                stack.push_back({b.right, index, it.depth + 1, true});
                stack.push_back({b.left, index, it.depth + 1, false});
            }
            slots.push_back(slot);
        }
    };
    // The output arrays are value-initialised (and their pages faulted in) while the walk runs:
    // sized for every node and primitive there is, then cut to what the walk reached.
    std::vector<uint8_t> cut;
    tbb::parallel_invoke(walk, [&] { cut = cut_primitives(tree); }, [&] { scene.nodes.resize(bin.nodes.size()); },
                         [&] { scene.primitives.resize(tree.primitives.size()); },
                         [&] { scene.provenance.resize(tree.primitives.size()); });
    scene.nodes.resize(slots.size());
    scene.primitives.resize(leaves);
    scene.provenance.resize(leaves);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, slots.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
            const Slot& s = slots[i];
            const BinaryNode& b = bin.nodes[s.bin_node];
            kernel::CsgNode& n = scene.nodes[i];
            store_box(b.box, n.box_min, n.box_max);
            if (b.kind == NodeKind::Leaf) {
                n.info = {CSG_LEAF, s.leaf, 0, 0};
                const Primitive& p = tree.primitives[b.primitive];
                scene.primitives[s.leaf] = make_primitive(p, cut[b.primitive]);
                scene.provenance[s.leaf] = p.where;
            } else {
                uint32_t op = b.kind == NodeKind::Union          ? CSG_UNION
                              : b.kind == NodeKind::Intersection ? CSG_INTERSECTION
                                                                 : CSG_DIFFERENCE;
                n.info = {op, uint32_t(i + 1), s.right, 0};
            }
        }
    });
    // Planes and meshes are shared between primitives and appended in pre-order of first use:
    // serial, and only over the leaves that have them.
    std::unordered_map<uint32_t, std::pair<uint32_t, uint32_t>> plane_slots;
    std::unordered_map<uint32_t, MeshSlot> mesh_slots;
    const bool shared_shapes = !tree.polyhedra.empty() || !tree.meshes.empty();
    // Faces of many-planed polyhedra are rebuilt first, in parallel (1-3 ms each).
    std::vector<uint32_t> to_mesh;
    std::vector<char> wanted(tree.polyhedra.size(), 0);
    for (size_t k = 0; shared_shapes && k < slots.size(); ++k) {
        if (slots[k].leaf == kNoIndex) continue;
        const Primitive& p = tree.primitives[bin.nodes[slots[k].bin_node].primitive];
        if (p.kind == PrimitiveKind::ConvexPolyhedron && !wanted[p.shape] && tree.polyhedra[p.shape].planes.size() > kMaxPlanesTracedAsPlanes)
            wanted[p.shape] = 1, to_mesh.push_back(p.shape);
    }
    std::vector<std::optional<TriangleMesh>> rebuilt(to_mesh.size());
    tbb::parallel_for(size_t(0), to_mesh.size(), [&](size_t i) { rebuilt[i] = convex_polyhedron_mesh(tree.polyhedra[to_mesh[i]]); });
    std::unordered_map<uint32_t, const TriangleMesh*> polyhedron_meshes;
    for (size_t i = 0; i < to_mesh.size(); ++i)
        if (rebuilt[i]) polyhedron_meshes.emplace(to_mesh[i], &*rebuilt[i]);
    std::unordered_map<uint32_t, MeshSlot> polyhedron_slots;
    for (size_t k = 0; shared_shapes && k < slots.size(); ++k) {
        const Slot& s = slots[k];
        if (s.leaf == kNoIndex) continue;
        const Primitive& p = tree.primitives[bin.nodes[s.bin_node].primitive];
        if (p.kind == PrimitiveKind::ConvexPolyhedron || p.kind == PrimitiveKind::Mesh)
            attach_shape(tree, p, scene, s.leaf, plane_slots, mesh_slots, polyhedron_meshes, polyhedron_slots);
    }
    // Every operation on the deepest path holds one frame while its child is evaluated.
    scene.stack_bound = scene.height;
    for (uint32_t o : bin.objects) scene.objects.push_back({o == kNoIndex ? kNoIndex : flat_index[o], Affine{}});
    return scene;
}

FlatScene flatten(const Tree& tree, const FlattenOptions& options) { return layout(tree, binarize(tree, options)); }

}  // namespace csgray
