#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/content_digest.h"
#include "core/progress_line.h"
#include "ground_truth/exact_mesh.h"
#include "ground_truth/ground_truth.h"
#include "ground_truth/mesh_cache.h"
#include "ground_truth/mesh_volume.h"
#include "ground_truth/separation.h"

namespace csgray::ground_truth {

namespace {

// Bump when the tessellation or the evaluation changes, so old cache files stop matching.
constexpr uint32_t kEvaluationVersion = 6;  // 5: broken Mesh leaves repaired or left out; warnings cached. 6: equal corners welded before a leaf is called open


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

// A node's operands in evaluation order. With `spread`, a difference's subtracted unions give
// their children as separate subtrahends: a - (b + c) = a - b - c, and the union of crossing
// subtrahends (a Menger sponge's three sets of bars) is never built. With `flatten`, a union's
// union operands (OpenSCAD's nested groups) give theirs: the separation then merges each operand
// with whatever it touches in the whole union, so two cylinders that only touch along an edge
// (example022) meet after the cube that covers the edge, not before it. `same_frame(a, b)`: a
// nested union is flattened only if it is evaluated in its parent's rotation frame.
template <class SameFrame>
std::vector<uint32_t> operands_of(const Tree& tree, const TreeNode& n, bool spread, bool flatten, const SameFrame& same_frame) {
    if (n.kind == NodeKind::Union && flatten) {
        std::vector<uint32_t> out;
        std::vector<uint32_t> pending(n.children.rbegin(), n.children.rend());
        const uint32_t self = uint32_t(&n - tree.nodes.data());
        while (!pending.empty()) {
            const uint32_t c = pending.back();
            pending.pop_back();
            const TreeNode& cn = tree.nodes[c];
            if (cn.kind == NodeKind::Union && same_frame(self, c)) pending.insert(pending.end(), cn.children.rbegin(), cn.children.rend());
            else out.push_back(c);
        }
        return out;
    }
    if (!spread || n.kind != NodeKind::Difference) return n.children;
    std::vector<uint32_t> out{n.children[0]};
    for (size_t i = 1; i < n.children.size(); ++i) {
        const TreeNode& c = tree.nodes[n.children[i]];
        if (c.kind == NodeKind::Union) out.insert(out.end(), c.children.begin(), c.children.end());
        else out.push_back(n.children[i]);
    }
    return out;
}

// Booleans the evaluation will run at most (one per operand after the first), for progress.
template <class SameFrame>
uint64_t count_booleans(const Tree& tree, bool spread, bool flatten, const SameFrame& same_frame) {
    uint64_t count = 0;
    std::vector<uint32_t> stack{tree.root};
    while (!stack.empty()) {
        const TreeNode& n = tree.nodes[stack.back()];
        stack.pop_back();
        if (n.kind == NodeKind::Leaf) continue;
        const std::vector<uint32_t> ops = operands_of(tree, n, spread, flatten, same_frame);
        count += ops.size() - 1;
        stack.insert(stack.end(), ops.begin(), ops.end());
    }
    return count;
}


// A rotation a subtree's leaves share (up to axis permutations and scales): evaluated in that
// rotation's frame, the faces of a rotated Menger sponge's cubes are axis-aligned again, so
// coplanar faces have equal coordinates and CGAL's interval filters decide their predicates,
// where in world coordinates every coplanarity falls to exact rationals (gmp's gcd was 80% of
// example024's time).
struct Rotation {
    double r[3][3];    // columns: the frame's axes in world space (unit, orthogonal to ~1e-6:
                       // a .csg prints its matrices to 6 digits)
    double inv[3][3];  // r's inverse: the frame's map is r itself, not an orthonormalised one
};

bool invert(const double (*a)[3], double (*out)[3]) {
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if (!(std::fabs(det) > 1e-6) || !std::isfinite(det)) return false;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
            out[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
        }
    return true;
}

bool orthogonal_columns(const Affine& t, Rotation& out) {
    Vec3 c[3];
    for (int j = 0; j < 3; ++j) c[j] = {t.m[0][size_t(j)], t.m[1][size_t(j)], t.m[2][size_t(j)]};
    for (int j = 0; j < 3; ++j) {
        const double n = length(c[j]);
        if (!(n > 0) || !std::isfinite(n)) return false;
        c[j] = c[j] / n;
    }
    if (std::fabs(dot(c[0], c[1])) > 1e-4 || std::fabs(dot(c[0], c[2])) > 1e-4 || std::fabs(dot(c[1], c[2])) > 1e-4) return false;
    if (dot(cross(c[0], c[1]), c[2]) < 0) c[2] = c[2] * -1.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out.r[i][j] = j == 0 ? c[0][i] : j == 1 ? c[1][i] : c[2][i];
    return invert(out.r, out.inv);
}

// Whether the columns of R^-1 * M each have one entry that is not negligible.
bool aligned(const Rotation& r, const double (*m)[3]) {
    for (int j = 0; j < 3; ++j) {
        double col[3], big = 0;
        for (int i = 0; i < 3; ++i) {
            col[i] = r.inv[i][0] * m[0][j] + r.inv[i][1] * m[1][j] + r.inv[i][2] * m[2][j];
            big = std::max(big, std::fabs(col[i]));
        }
        int count = 0;
        for (double x : col) count += std::fabs(x) > 1e-9 * big;
        if (count != 1) return false;
    }
    return true;
}

bool compatible(const Rotation& a, const Rotation& b) { return aligned(a, b.r); }

bool is_axis_aligned(const Rotation& r) {
    const double id[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Rotation world;
    std::memcpy(world.r, id, sizeof id);
    std::memcpy(world.inv, id, sizeof id);
    return aligned(world, r.r);
}

// Per node: the index of its shared rotation in `rotations`, or -1.
std::vector<int> shared_rotations(const Tree& tree, std::vector<Rotation>& rotations) {
    std::vector<int> id(tree.nodes.size(), -1);
    std::vector<std::pair<uint32_t, bool>> stack{{tree.root, false}};
    while (!stack.empty()) {
        auto [node, expanded] = stack.back();
        stack.pop_back();
        const TreeNode& n = tree.nodes[node];
        if (n.kind == NodeKind::Leaf) {
            Rotation r;
            if (orthogonal_columns(tree.primitives[n.primitive].transform, r)) {
                int found = -1;
                for (size_t k = 0; k < rotations.size() && found < 0; ++k)
                    if (compatible(rotations[k], r)) found = int(k);
                if (found < 0 && rotations.size() < 64) rotations.push_back(r), found = int(rotations.size() - 1);
                id[node] = found;
            }
            continue;
        }
        if (!expanded) {
            stack.push_back({node, true});
            for (uint32_t c : n.children) stack.push_back({c, false});
            continue;
        }
        int shared = id[n.children[0]];
        for (uint32_t c : n.children)
            if (id[c] != shared) shared = -1;
        id[node] = shared;
    }
    return id;
}

// t's entries rounded to 12 significant digits (translations below 1e-9 of the scale to zero):
// the frame change R^T * (R * M) gives M within ulps, and faces meant to be coplanar must get
// equal coordinates again. Moves no point by more than 1e-11 of the model's size.
Affine snapped(const Affine& t) {
    double scale = 0;
    for (const auto& row : t.m)
        for (double x : row) scale = std::max(scale, std::fabs(x));
    Affine out = t;
    for (auto& row : out.m)
        for (double& x : row) {
            if (std::fabs(x) < 1e-9 * scale) {
                x = 0;
                continue;
            }
            const double q = std::pow(10.0, 11 - std::floor(std::log10(std::fabs(x))));
            x = std::round(x * q) / q;
        }
    return out;
}

Affine to_local(const Rotation& r, const Affine& t) {
    Affine out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 3; ++k) s += r.inv[i][k] * t.m[size_t(k)][size_t(j)];
            out.m[size_t(i)][size_t(j)] = s;
        }
    return snapped(out);
}

Affine to_world(const Rotation& r) {
    Affine out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) out.m[size_t(i)][size_t(j)] = j < 3 ? r.r[i][j] : 0;
    return out;
}

// A union's operands kept apart: pairwise separated solids, appended only when the union is done.
struct Part {
    ExactMesh mesh;
    Extent extent;
};

struct Frame {
    uint32_t node;
    std::vector<uint32_t> operands;
    size_t next_child = 0;
    bool has_result = false;
    ExactMesh result;
    bool extent_valid = false;  // result's extent, for difference and intersection
    Extent extent;
    std::vector<Part> parts;    // union with separation
    bool frame_root = false;    // its subtree is evaluated in `active` rotation's frame
};

// What the progress line (core/progress_line.h) says while a tree is evaluated: the booleans done
// and the faces of the latest result (atomics: the evaluation counts them, the line's thread
// reads them), then the rounding and checking of the result (set under the line's lock).
struct BooleanProgress {
    explicit BooleanProgress(uint64_t total) : total(total) {}
    const uint64_t total;
    std::atomic<uint64_t> done{0};
    std::atomic<size_t> faces{0};
    bool checking = false;
    size_t check_triangles = 0;
    std::chrono::steady_clock::time_point check_start;
    // The line's thread only: when `done` last moved.
    uint64_t last_done = 0;
    std::chrono::steady_clock::time_point last_change = std::chrono::steady_clock::now();

    std::string line(double t) {
        const auto now = std::chrono::steady_clock::now();
        if (checking) {
            // Rounding and the box-intersection sweep: about 2 s per 10^4 triangles on the 2
            // loaded cores this was measured on (example024: 67042 in 14 s).
            return format_text("csgray: CGAL: rounding and checking %zu triangles, %.1f s (%.1f s total, about %.0f s expected)",
                               check_triangles, std::chrono::duration<double>(now - check_start).count(), t,
                               std::max(1.0, double(check_triangles) * 2e-4));
        }
        const uint64_t d = done;
        if (d != last_done) last_done = d, last_change = now;
        const double running = std::chrono::duration<double>(now - last_change).count();
        // By operands, a rough guide: the last booleans of a tree are often the largest, so a
        // boolean running long is said as such.
        const std::string eta = running > 2 ? format_text(", this boolean running for %.0f s", running) : progress_estimate(t, d, total);
        return format_text("csgray: CGAL: booleans %llu/%llu, %zu faces, %.1f s%s", (unsigned long long)d, (unsigned long long)total,
                           size_t(faces), t, eta.c_str());
    }
};

Levers levers_from_environment(Levers l) {
    // For measuring each lever (bench/exact_mesh_speed.py): CSGRAY_CGAL_LEVERS=none, or a list
    // of round,separate,spread.
    const char* e = std::getenv("CSGRAY_CGAL_LEVERS");
    if (!e) return l;
    const std::string s = e;
    l.round_between = s.find("round") != std::string::npos;
    l.separate = s.find("separate") != std::string::npos;
    l.spread_differences = s.find("spread") != std::string::npos;
    l.common_frame = s.find("frame") != std::string::npos;
    l.flatten_unions = s.find("flatten") != std::string::npos;
    return l;
}

}  // namespace

namespace {
std::atomic<bool> mesh_cache_disabled{false};
}  // namespace

void disable_mesh_cache() { mesh_cache_disabled = true; }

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
    const Levers l = levers_from_environment(o.levers);
    d.value(uint32_t(l.round_between) | uint32_t(l.separate) << 1 | uint32_t(l.spread_differences) << 2 |
            uint32_t(l.common_frame) << 3 | uint32_t(l.flatten_unions) << 4);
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
    if (o.use_cache && !mesh_cache_disabled) {
        cache_file = (o.cache_dir.empty() ? default_cache_dir() : o.cache_dir) + "/" + evaluation_key(input, o, chord) + ".mesh";
        // A cached mesh is held to this run's --max-triangles, as a fresh one would be.
        if (read_cached_mesh(cache_file, input, out)) {
            if (o.progress)
                std::fprintf(stderr, "csgray: CGAL: mesh read from the cache, %s (--no-cache evaluates again)\n", cache_file.c_str());
            return check_mesh_triangles(o.limits, out.mesh.triangles.size(), {cache_file});
        }
    }

    TessellationOptions topt{o.mode, chord, o.fn, o.fa, o.fs, o.limits};
    // Faceted: spheres and cones become convex polyhedra first, so they take the exact-hull path.
    Tree faceted_copy;
    if (o.mode == Tessellation::Faceted) {
        if (Status st = facet_tree(input, topt, faceted_copy); !st.ok) return st;
    }
    const Tree& tree = o.mode == Tessellation::Faceted ? faceted_copy : input;
    const Levers lv = levers_from_environment(o.levers);
    std::vector<Rotation> rotations;
    const std::vector<int> rotation_of = lv.common_frame ? shared_rotations(tree, rotations) : std::vector<int>();
    // A nested union whose leaves share a rotation its parent's do not is kept whole, so that it is
    // still evaluated in its own frame.
    auto same_frame = [&](uint32_t parent, uint32_t child) {
        if (rotation_of.empty() || rotation_of[child] < 0) return true;
        return rotation_of[parent] == rotation_of[child] || is_axis_aligned(rotations[size_t(rotation_of[child])]);
    };
    const uint64_t total = count_booleans(tree, lv.spread_differences, lv.flatten_unions, same_frame);
    const auto start = std::chrono::steady_clock::now();
    BooleanProgress progress(total);
    ProgressLine line(o.progress && total > 0, [&](double t) { return progress.line(t); });
    const std::vector<Vec3> directions = separation_directions(tree);
    std::vector<Vec3> corners;
    auto extent_of_mesh = [&](const ExactMesh& m) {
        m.corners(corners);
        return extent_of(corners, directions);
    };
    // Booleans done with Nef polyhedra (corefinement refused them): one warning, the first named.
    size_t nef_booleans = 0;
    SourceLocation first_nef;
    int32_t first_nef_leaf = -1;
    // Per warning, the input index of the leaf it names (-1: none), so a cached mesh's warnings
    // are said again at the current tree's locations.
    std::vector<int32_t> warning_leaf;
    int active = -1;  // the rotation whose frame the leaves are evaluated in, or -1: world
    auto new_frame = [&](uint32_t node) {
        Frame f{node};
        if (tree.nodes[node].kind != NodeKind::Leaf) {
            f.operands = operands_of(tree, tree.nodes[node], lv.spread_differences, lv.flatten_unions, same_frame);
            if (active < 0 && lv.common_frame && rotation_of[node] >= 0 && !is_axis_aligned(rotations[size_t(rotation_of[node])]))
                f.frame_root = true, active = rotation_of[node];
        }
        return f;
    };

    // Post-order with an explicit stack; each operation folds its operands into one result as
    // they arrive, so at most one pending result per level is alive.
    std::vector<Frame> stack;
    stack.push_back(new_frame(tree.root));
    ExactMesh final_mesh;
    while (!stack.empty()) {
        const size_t top = stack.size() - 1;
        const TreeNode& n = tree.nodes[stack[top].node];
        ExactMesh produced;
        if (n.kind == NodeKind::Leaf) {
            Primitive p = tree.primitives[n.primitive];
            if (active >= 0) p.transform = to_local(rotations[size_t(active)], p.transform);
            TriangleMesh leaf;
            if (p.kind == PrimitiveKind::ConvexPolyhedron && p.shape < tree.polyhedra.size() && is_invertible(p.transform)) {
                // Faceted spheres of $fn = 100 have facets too thin to rebuild faces from planes
                // reliably; the exact hull of the corners is the same convex solid.
                std::vector<Vec3> pts;
                for (const Vec3& v : tree.polyhedra[p.shape].vertices) pts.push_back(p.transform.point(v));
                if (Status st = ExactMesh::from_convex_points(pts, int32_t(p.input_index), p.where, produced); !st.ok)
                    return st;
            } else {
                // Only a Mesh leaf comes from outside; every other tessellation is simple by construction.
                const bool foreign = p.kind == PrimitiveKind::Mesh;
                if (Status st = tessellate_leaf(tree, p, topt, leaf); !st.ok) return st;
                std::string repaired;
                if (Status st = ExactMesh::from_triangles(leaf, int32_t(p.input_index), p.where, foreign, produced,
                                                          foreign ? &repaired : nullptr);
                    !st.ok)
                    return st;
                if (!repaired.empty() && produced.empty()) {
                    // OpenSCAD converts a leaf to a Nef polyhedron (and refuses an open one) only
                    // where it meets a boolean of two or more operands; the whole model as one
                    // polyhedron it exports as it is, open, which no closed mesh can hold.
                    bool in_boolean = false;
                    for (size_t i = 0; i < top; ++i) in_boolean |= stack[i].operands.size() >= 2;
                    if (!in_boolean)
                        return Status::error(p.where, "the mesh is not closed and is the whole model (OpenSCAD exports it "
                                                      "as it is, open; a closed mesh cannot hold it)");
                }
                if (!repaired.empty()) {
                    out.warnings.push_back(Diagnostic::warning(p.where, repaired));
                    warning_leaf.push_back(int32_t(p.input_index));
                }
            }
        } else if (stack[top].next_child < stack[top].operands.size()) {
            const uint32_t child = stack[top].operands[stack[top].next_child++];
            stack.push_back(new_frame(child));
            continue;
        } else if (!stack[top].parts.empty()) {
            // The union's parts are apart: side by side they are the union.
            for (Part& part : stack[top].parts)
                if (Status st = produced.append(std::move(part.mesh)); !st.ok) return st;
        } else {
            produced = std::move(stack[top].result);
        }
        if (stack[top].frame_root) {
            produced.transform(to_world(rotations[size_t(active)]));
            active = -1;
        }
        stack.pop_back();
        if (stack.empty()) {
            final_mesh = std::move(produced);
            break;
        }
        Frame& parent = stack.back();
        const TreeNode& pn = tree.nodes[parent.node];
        // Name the operand that made it fail: its first leaf's location.
        auto operand_leaf = [&]() -> const Primitive& {
            uint32_t at = parent.operands[parent.next_child - 1];
            while (tree.nodes[at].kind != NodeKind::Leaf) at = tree.nodes[at].children[0];
            return tree.primitives[tree.nodes[at].primitive];
        };
        auto operand_location = [&] { return operand_leaf().where; };
        auto located = [&](Status st) {
            st.where = operand_location();
            return st;
        };
        bool nef = false;
        auto note_nef = [&] {
            if (nef && nef_booleans++ == 0) first_nef = operand_location(), first_nef_leaf = int32_t(operand_leaf().input_index);
            nef = false;
        };
        const bool first = parent.next_child == 1;
        if (pn.kind == NodeKind::Union && lv.separate) {
            if (!first) progress.done++;
            if (!produced.empty()) {
                Part part{std::move(produced), {}};
                part.extent = extent_of_mesh(part.mesh);
                // Merge with every part it is not apart from, until it is apart from all the rest.
                for (bool merged = true; merged;) {
                    merged = false;
                    for (size_t i = 0; i < parent.parts.size(); ++i) {
                        if (separated(part.extent, parent.parts[i].extent)) continue;
                        ExactMesh other = std::move(parent.parts[i].mesh);
                        parent.parts.erase(parent.parts.begin() + std::ptrdiff_t(i));
                        if (Status st = other.combine(NodeKind::Union, std::move(part.mesh), lv.round_between, &nef); !st.ok)
                            return located(st);
                        note_nef();
                        part.mesh = std::move(other);
                        part.extent = extent_of_mesh(part.mesh);
                        progress.faces = part.mesh.face_count();
                        merged = true;
                        break;
                    }
                }
                parent.parts.push_back(std::move(part));
            }
            continue;
        }
        if (!parent.has_result) {
            parent.result = std::move(produced);
            parent.has_result = true;
            parent.extent_valid = false;
        } else {
            bool apart = false;
            if (lv.separate && pn.kind != NodeKind::Union && !parent.result.empty() && !produced.empty()) {
                if (!parent.extent_valid) parent.extent = extent_of_mesh(parent.result), parent.extent_valid = true;
                apart = separated(parent.extent, extent_of_mesh(produced));
            }
            if (apart) {
                // Apart: a difference keeps its first operand, an intersection is empty.
                if (pn.kind == NodeKind::Intersection) parent.result = ExactMesh();
            } else {
                if (Status st = parent.result.combine(pn.kind, std::move(produced), lv.round_between, &nef); !st.ok)
                    return located(st);
                note_nef();
                parent.extent_valid = false;
            }
            progress.done++;
            progress.faces = parent.result.face_count();
        }
        // Nothing the remaining operands do can revive an empty intersection or difference.
        if (parent.result.empty() && pn.kind != NodeKind::Union) {
            progress.done += parent.operands.size() - parent.next_child;
            parent.next_child = parent.operands.size();
        }
    }

    if (nef_booleans > 0)
        out.warnings.push_back(Diagnostic::warning(
            first_nef, std::to_string(nef_booleans) + (nef_booleans == 1 ? " boolean" : " booleans") +
                           " (the first with the operand here) had no 2-manifold result by corefinement (solids touching along an "
                           "edge or at a vertex) and were done with CGAL's Nef polyhedra, as OpenSCAD does every boolean (slower)")),
            warning_leaf.push_back(first_nef_leaf);
    if (!final_mesh.manifold())
        return Status::error(first_nef, "the result is not a 2-manifold: solids touch along an edge or at a vertex and no later "
                                        "operation covers it (first at the operand here); a triangle mesh cannot hold it");
    const auto booleans_done = std::chrono::steady_clock::now();
    line.update([&] {
        progress.checking = true;
        progress.check_triangles = final_mesh.face_count();
        progress.check_start = std::chrono::steady_clock::now();
    });
    final_mesh.to_triangles(out.mesh, out.face_leaf);
    size_t folded = 0;
    if (Status st = check_rounded_mesh(out.mesh, folded); !st.ok) return st;
    if (folded > 0)
        out.warnings.push_back(Diagnostic::warning({}, std::to_string(folded) +
                                                     " pairs of faces intersect once the exact result is rounded to doubles "
                                                     "(thin slivers folded by an ulp where the exact result had faces nearly touching): a ray cast "
                                                     "is off by rounding at most there, but a slicer or a mesh check may report the mesh as "
                                                     "self-intersecting; most slicers repair it or print it as is")),
            warning_leaf.push_back(-1);
    // The volume of the mesh every consumer gets, summed accurately in doubles.
    out.volume = accurate_volume(out.mesh);
    out.chord_error = chord;
    const auto end = std::chrono::steady_clock::now();
    line.stop();
    if (o.progress && total > 0)
        std::fprintf(stderr, "csgray: CGAL: %llu booleans, %zu triangles, %.1f s (of which checking and rounding the result %.1f s)\n",
                     (unsigned long long)progress.done.load(), out.mesh.triangles.size(), std::chrono::duration<double>(end - start).count(),
                     std::chrono::duration<double>(end - booleans_done).count());
    if (!cache_file.empty()) {
        out.cache_file = cache_file;
        // A cache that cannot be written costs only time: warn, keep the result.
        if (Status st = write_cached_mesh(cache_file, out, warning_leaf); !st.ok)
            std::fprintf(stderr, "csgray: warning: %s\n", st.to_string().c_str());
        else if (o.progress)
            std::fprintf(stderr, "csgray: CGAL: mesh stored in the cache, %s\n", cache_file.c_str());
    }
    return Status::success();
}

}  // namespace csgray::ground_truth
