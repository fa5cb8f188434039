#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/content_digest.h"
#include "ground_truth/exact_mesh.h"
#include "ground_truth/ground_truth.h"
#include "ground_truth/mesh_cache.h"

namespace csgray::ground_truth {

namespace {

// Bump when the tessellation or the evaluation changes, so old cache files stop matching.
constexpr uint32_t kEvaluationVersion = 1;


Box reachable_bounds(const Tree& tree) {
    Box box;
    if (tree.empty()) return box;
    std::vector<uint32_t> stack{tree.root};
    while (!stack.empty()) {
        const TreeNode& n = tree.nodes[stack.back()];
        stack.pop_back();
        if (n.kind == NodeKind::Leaf) box = merge(box, primitive_bounds(tree, tree.primitives[n.primitive]));
        else stack.insert(stack.end(), n.children.begin(), n.children.end());
    }
    return box;
}

// Booleans the evaluation will run (one per operand after the first), for progress.
uint64_t count_booleans(const Tree& tree) {
    uint64_t count = 0;
    std::vector<uint32_t> stack{tree.root};
    while (!stack.empty()) {
        const TreeNode& n = tree.nodes[stack.back()];
        stack.pop_back();
        if (n.kind != NodeKind::Leaf) count += n.children.size() - 1;
        stack.insert(stack.end(), n.children.begin(), n.children.end());
    }
    return count;
}

struct Frame {
    uint32_t node;
    size_t next_child = 0;
    bool has_result = false;
    ExactMesh result;
};

}  // namespace

std::string default_cache_dir() {
    if (const char* d = std::getenv("CSGRAY_CACHE_DIR"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/csgray";
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/csgray";
    return ".csgray-cache";
}

std::string evaluation_key(const Tree& tree, const EvaluateOptions& o, double chord_error) {
    ContentDigest d;
    d.value(kEvaluationVersion);
    d.value(uint32_t(o.mode));
    if (o.mode == Tessellation::Smooth) d.value(chord_error);
    else d.value(o.fn), d.value(o.fa), d.value(o.fs);
    if (tree.empty()) return d.hex();
    std::vector<uint32_t> stack{tree.root};
    while (!stack.empty()) {
        const TreeNode& n = tree.nodes[stack.back()];
        stack.pop_back();
        d.value(uint32_t(n.kind));
        d.value(uint64_t(n.children.size()));
        for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back(*c);
        if (n.kind != NodeKind::Leaf) continue;
        const Primitive& p = tree.primitives[n.primitive];
        d.value(uint32_t(p.kind));
        d.value(p.transform.m);
        d.value(p.input_index);
        if (p.kind == PrimitiveKind::Cone) d.value(p.cone_r0), d.value(p.cone_r1);
        if (p.kind == PrimitiveKind::Torus) d.value(p.torus_minor);
        if (p.kind == PrimitiveKind::ConvexPolyhedron && p.shape < tree.polyhedra.size()) {
            const ConvexPolyhedron& poly = tree.polyhedra[p.shape];
            d.value(uint64_t(poly.planes.size()));
            d.bytes(poly.planes.data(), poly.planes.size() * sizeof(Plane));
            d.value(uint64_t(poly.vertices.size()));
            d.bytes(poly.vertices.data(), poly.vertices.size() * sizeof(Vec3));
        }
        if (p.kind == PrimitiveKind::Mesh && p.shape < tree.meshes.size()) {
            const TriangleMesh& m = tree.meshes[p.shape];
            d.value(uint64_t(m.vertices.size()));
            d.bytes(m.vertices.data(), m.vertices.size() * sizeof(Vec3));
            d.value(uint64_t(m.triangles.size()));
            d.bytes(m.triangles.data(), m.triangles.size() * sizeof(m.triangles[0]));
        }
    }
    return d.hex();
}

Status evaluate(const Tree& input, const EvaluateOptions& o, EvaluatedMesh& out) {
    out = EvaluatedMesh{};
    const Box bounds = reachable_bounds(input);
    const double chord = o.chord_error > 0 ? o.chord_error : o.chord_fraction * std::max(bounds.diagonal(), 1e-300);
    if (!(chord > 0) || !std::isfinite(chord)) return Status::error({}, "the chord error must be positive and finite");
    if (input.empty()) return Status::success();

    std::string cache_file;
    if (o.use_cache) {
        cache_file = (o.cache_dir.empty() ? default_cache_dir() : o.cache_dir) + "/" + evaluation_key(input, o, chord) + ".mesh";
        // A cached mesh is held to this run's --max-triangles, as a fresh one would be.
        if (read_cached_mesh(cache_file, out))
            return check_mesh_triangles(o.limits, out.mesh.triangles.size(), {cache_file});
    }

    TessellationOptions topt{o.mode, chord, o.fn, o.fa, o.fs, o.limits};
    // Faceted: spheres and cones become convex polyhedra first, so they take the exact-hull path.
    Tree faceted_copy;
    if (o.mode == Tessellation::Faceted) {
        if (Status st = facet_tree(input, topt, faceted_copy); !st.ok) return st;
    }
    const Tree& tree = o.mode == Tessellation::Faceted ? faceted_copy : input;
    const uint64_t total = count_booleans(tree);
    uint64_t done = 0;
    const auto start = std::chrono::steady_clock::now();
    auto last_report = start;

    // Post-order with an explicit stack; each operation folds its operands into one result as
    // they arrive, so at most one pending result per level is alive.
    std::vector<Frame> stack;
    stack.push_back({tree.root});
    ExactMesh final_mesh;
    while (!stack.empty()) {
        const size_t top = stack.size() - 1;
        const TreeNode& n = tree.nodes[stack[top].node];
        ExactMesh produced;
        if (n.kind == NodeKind::Leaf) {
            const Primitive& p = tree.primitives[n.primitive];
            TriangleMesh leaf;
            if (p.kind == PrimitiveKind::ConvexPolyhedron && p.shape < tree.polyhedra.size() && is_invertible(p.transform)) {
                // Faceted spheres of $fn = 100 have facets too thin to rebuild faces from planes
                // reliably; the exact hull of the corners is the same convex solid.
                std::vector<Vec3> corners;
                for (const Vec3& v : tree.polyhedra[p.shape].vertices) corners.push_back(p.transform.point(v));
                if (Status st = ExactMesh::from_convex_points(corners, int32_t(p.input_index), p.where, produced); !st.ok)
                    return st;
            } else {
                // Only a Mesh leaf comes from outside; every other tessellation is simple by construction.
                const bool foreign = p.kind == PrimitiveKind::Mesh;
                if (Status st = tessellate_leaf(tree, p, topt, leaf); !st.ok) return st;
                if (Status st = ExactMesh::from_triangles(leaf, int32_t(p.input_index), p.where, foreign, produced); !st.ok)
                    return st;
            }
        } else if (stack[top].next_child < n.children.size()) {
            stack.push_back({n.children[stack[top].next_child++]});
            continue;
        } else {
            produced = std::move(stack[top].result);
        }
        stack.pop_back();
        if (stack.empty()) {
            final_mesh = std::move(produced);
            break;
        }
        Frame& parent = stack.back();
        const TreeNode& pn = tree.nodes[parent.node];
        if (!parent.has_result) {
            parent.result = std::move(produced);
            parent.has_result = true;
        } else {
            if (Status st = parent.result.combine(pn.kind, std::move(produced)); !st.ok) {
                // Name the operand that made it fail: its first leaf's location.
                uint32_t at = pn.children[parent.next_child - 1];
                while (tree.nodes[at].kind != NodeKind::Leaf) at = tree.nodes[at].children[0];
                st.where = tree.primitives[tree.nodes[at].primitive].where;
                return st;
            }
            ++done;
            auto now = std::chrono::steady_clock::now();
            if (o.progress && now - last_report > std::chrono::seconds(1)) {
                last_report = now;
                std::fprintf(stderr, "csgray: CGAL: %llu/%llu booleans, %zu faces, %.1f s\n", (unsigned long long)done,
                             (unsigned long long)total, parent.result.face_count(),
                             std::chrono::duration<double>(now - start).count());
            }
        }
        // Nothing the remaining operands do can revive an empty intersection or difference.
        if (parent.result.empty() && pn.kind != NodeKind::Union) {
            done += pn.children.size() - parent.next_child;
            parent.next_child = pn.children.size();
        }
    }

    const auto booleans_done = std::chrono::steady_clock::now();
    final_mesh.to_triangles(out.mesh, out.face_leaf);
    size_t folded = 0;
    if (Status st = check_rounded_mesh(out.mesh, folded); !st.ok) return st;
    if (folded > 0)
        out.warnings.push_back(Diagnostic::warning({}, std::to_string(folded) +
                                                     " pairs of faces intersect once the exact result is rounded to doubles "
                                                     "(thin slivers folded by rounding; harmless for ray casting)"));
    out.volume = final_mesh.volume();
    out.chord_error = chord;
    const auto end = std::chrono::steady_clock::now();
    if (o.progress && total > 0)
        std::fprintf(stderr, "csgray: CGAL: %llu booleans, %zu triangles, %.1f s (of which checking and rounding the result %.1f s)\n",
                     (unsigned long long)total, out.mesh.triangles.size(), std::chrono::duration<double>(end - start).count(),
                     std::chrono::duration<double>(end - booleans_done).count());
    if (!cache_file.empty()) {
        out.cache_file = cache_file;
        // A cache that cannot be written costs only time: warn, keep the result.
        if (Status st = write_cached_mesh(cache_file, out); !st.ok)
            std::fprintf(stderr, "csgray: warning: %s\n", st.to_string().c_str());
    }
    return Status::success();
}

}  // namespace csgray::ground_truth
