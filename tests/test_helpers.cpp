#include "test_helpers.h"

#include <gtest/gtest.h>

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/flatten.h"
#include "core/kernel.h"
#include "core/render_frame.h"

namespace csgray::test {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

Vec3 random_unit(Rng& rng) {
    std::normal_distribution<double> n;
    return normalize(Vec3{n(rng), n(rng), n(rng)});
}

Affine random_axis_rotation(Rng& rng) {
    Vec3 a = random_unit(rng);
    double t = uniform(rng, 0, 2 * M_PI), c = std::cos(t), s = std::sin(t), k = 1 - c;
    Affine r;
    r.m = {{{c + a.x * a.x * k, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s, 0},
            {a.y * a.x * k + a.z * s, c + a.y * a.y * k, a.y * a.z * k - a.x * s, 0},
            {a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, c + a.z * a.z * k, 0}}};
    return r;
}

Primitive torus_primitive(double minor, const Affine& transform, uint32_t input_index) {
    Primitive p;
    p.kind = PrimitiveKind::Torus;
    p.torus_minor = minor;
    p.transform = transform;
    p.input_index = input_index;
    return p;
}

FlatScene one_torus_scene(double minor, const Affine& transform) {
    Tree tree;
    tree.root = tree.add_leaf(torus_primitive(minor, transform));
    return flatten(tree);
}

std::vector<RayHit> trace_kernel(const FlatScene& scene, const std::vector<Ray>& rays, uint64_t* aborted) {
    std::vector<RayHit> hits(rays.size());
    if (scene.empty()) return hits;  // flattening may prove the whole tree empty
    kernel::TraceContext ctx(scene);
    for (size_t i = 0; i < rays.size(); ++i) {
        kernel::CsgStats st{};
        const Ray& r = rays[i];
        kernel::CsgHit h = kernel::trace(ctx.view(), {r.origin.x, r.origin.y, r.origin.z},
                                         {r.direction.x, r.direction.y, r.direction.z}, r.tmin, 0,
                                         default_iteration_bound(scene), st);
        if (aborted) *aborted += st.aborted;
        hits[i] = to_ray_hit(scene, h);
    }
    return hits;
}

std::vector<RayHit> trace_with(Renderer& renderer, const std::vector<Ray>& rays) {
    std::vector<RayHit> hits(rays.size());
    TraceStats stats;
    EXPECT_TRUE(renderer.trace(rays, hits, stats).ok);
    return hits;
}

bool have_openscad() {
    static const bool have = run_command("openscad --version") == 0;
    return have;
}

std::string parameter_name(const std::string& text) {
    std::string n = text;
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
}

Frame traced_frame(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                   TraceStats& stats) {
    Frame frame;
    Status st = render_frame(renderer, scene, camera, width, height, stats, frame);
    EXPECT_TRUE(st.ok) << st.to_string();
    return frame;
}

namespace {

Affine random_rotation(Rng& rng) {
    // A uniformly random unit quaternion (Shoemake).
    double u1 = uniform(rng, 0, 1), u2 = uniform(rng, 0, 2 * M_PI), u3 = uniform(rng, 0, 2 * M_PI);
    double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    double x = a * std::sin(u2), y = a * std::cos(u2), z = b * std::sin(u3), w = b * std::cos(u3);
    Affine r;
    r.m = {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), 0},
            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 0},
            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y), 0}}};
    return r;
}

// A box [-1,1]^3 cut by a few random planes: a bounded convex solid with known planes.
ConvexPolyhedron random_convex(Rng& rng) {
    ConvexPolyhedron poly;
    for (int axis = 0; axis < 3; ++axis)
        for (double s : {-1.0, 1.0}) {
            Vec3 n;
            n[axis] = s;
            poly.planes.push_back({n, 1.0});
        }
    int cuts = 2 + int(rng() % 3);
    for (int i = 0; i < cuts; ++i) {
        Vec3 n = normalize(Vec3{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)});
        poly.planes.push_back({n, uniform(rng, 0.45, 0.95)});
    }
    const auto& P = poly.planes;
    for (size_t i = 0; i < P.size(); ++i)
        for (size_t j = i + 1; j < P.size(); ++j)
            for (size_t k = j + 1; k < P.size(); ++k) {
                Vec3 c = cross(P[j].normal, P[k].normal);
                double det = dot(P[i].normal, c);
                if (std::fabs(det) < 1e-9) continue;
                Vec3 x = (P[i].offset * c + P[j].offset * cross(P[k].normal, P[i].normal) +
                          P[k].offset * cross(P[i].normal, P[j].normal)) /
                         det;
                bool inside = true;
                for (const Plane& p : P) inside = inside && dot(p.normal, x) <= p.offset + 1e-9;
                if (inside) poly.vertices.push_back(x);
            }
    return poly;
}

// An L-shaped prism: closed, outward counter-clockwise triangles, and not convex.
TriangleMesh l_prism() {
    TriangleMesh m;
    const double xy[6][2] = {{-1, -1}, {1, -1}, {1, 0}, {0, 0}, {0, 1}, {-1, 1}};
    for (double z : {-0.5, 0.5})
        for (const auto& p : xy) m.vertices.push_back({p[0], p[1], z});
    // Fan from the reflex corner (index 3) covers the L without leaving it.
    const int fan[4][2] = {{4, 5}, {5, 0}, {0, 1}, {1, 2}};
    for (const auto& f : fan) {
        m.triangles.push_back({uint32_t(6 + 3), uint32_t(6 + f[0]), uint32_t(6 + f[1])});  // top, +z
        m.triangles.push_back({3u, uint32_t(f[1]), uint32_t(f[0])});                        // bottom, -z
    }
    for (uint32_t i = 0; i < 6; ++i) {
        uint32_t j = (i + 1) % 6;
        m.triangles.push_back({i, j, 6 + j});
        m.triangles.push_back({i, 6 + j, 6 + i});
    }
    return m;
}

Primitive random_primitive(Rng& rng, Tree& tree, uint32_t index, double spread) {
    Primitive p;
    p.input_index = index;
    p.kind = PrimitiveKind(rng() % 6);
    Affine center;
    switch (p.kind) {
        case PrimitiveKind::Box: center = Affine::translation({-0.5, -0.5, -0.5}); break;
        case PrimitiveKind::Cone: {
            center = Affine::translation({0, 0, -0.5});
            double other = (rng() % 4 == 0) ? 0.0 : uniform(rng, 0.1, 1.0);
            if (rng() % 2) p.cone_r0 = 1, p.cone_r1 = other;
            else p.cone_r0 = other, p.cone_r1 = 1;
            break;
        }
        case PrimitiveKind::ConvexPolyhedron:
            tree.polyhedra.push_back(random_convex(rng));
            p.shape = uint32_t(tree.polyhedra.size() - 1);
            center = Affine::scaling({0.5, 0.5, 0.5});
            break;
        case PrimitiveKind::Mesh:
            if (tree.meshes.empty()) tree.meshes.push_back(l_prism());
            p.shape = 0;
            center = Affine::scaling({0.5, 0.5, 0.5});
            break;
        case PrimitiveKind::Sphere: center = Affine::scaling({0.5, 0.5, 0.5}); break;
        case PrimitiveKind::Torus: {
            // Mostly ordinary rings, plus the extremes: thin tubes and the horn torus.
            uint64_t pick = rng() % 8;
            p.torus_minor = pick == 0 ? 0.01 : pick == 1 ? 1.0 : uniform(rng, 0.05, 0.7);
            double s = 0.6 / (1 + p.torus_minor);
            center = Affine::scaling({s, s, s});
            break;
        }
    }
    Vec3 scale{uniform(rng, 0.4, 1.8), uniform(rng, 0.4, 1.8), uniform(rng, 0.4, 1.8)};
    if (rng() % 8 == 0) scale.x = -scale.x;  // mirrors flip orientation; normals must survive it
    // Close together, so intersections and differences mostly leave something to see.
    Vec3 offset = Vec3{uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.6)} * spread;
    // Rotation * scale * rotation spans every affine map, shears included.
    p.transform = Affine::translation(offset) * random_rotation(rng) * Affine::scaling(scale) * random_rotation(rng) * center;
    p.has_color = true;
    p.color = {float(uniform(rng, 0, 1)), float(uniform(rng, 0, 1)), float(uniform(rng, 0, 1)), 1};
    p.where = {"random", int(index + 1), 1, ""};
    return p;
}

}  // namespace

Tree random_tree(uint64_t seed, const RandomTreeOptions& options) {
    Rng rng(seed);
    Tree tree;
    int leaves = options.min_leaves + int(rng() % uint64_t(options.max_leaves - options.min_leaves + 1));
    std::vector<uint32_t> pool;
    for (int i = 0; i < leaves; ++i) pool.push_back(tree.add_leaf(random_primitive(rng, tree, uint32_t(i), options.spread)));
    // Combine random groups until one root remains: shapes range from chains to balanced trees.
    while (pool.size() > 1) {
        size_t arity = (uniform(rng, 0, 1) < options.nary_probability) ? 3 + rng() % 2 : 2;
        arity = std::min(arity, pool.size());
        std::vector<uint32_t> children;
        for (size_t k = 0; k < arity; ++k) {
            size_t pick = rng() % pool.size();
            children.push_back(pool[pick]);
            pool.erase(pool.begin() + long(pick));
        }
        // Unions and differences as modellers write them; fewer intersections, which empty out fast.
        uint64_t pick_op = rng() % 10;
        NodeKind kind = pick_op < 4 ? NodeKind::Union : pick_op < 8 ? NodeKind::Difference : NodeKind::Intersection;
        pool.push_back(tree.add_operation(kind, children));
    }
    tree.root = pool[0];
    return tree;
}

Tree several_objects(int k, uint64_t seed, std::vector<std::vector<uint32_t>>& primitives_of) {
    Tree out;
    std::vector<uint32_t> roots;
    primitives_of.assign(size_t(k), {});
    for (int i = 0; i < k; ++i) {
        Tree t = test::random_tree(seed * 100 + uint64_t(i), {1, 8, 0.2});
        uint32_t node_base = uint32_t(out.nodes.size()), prim_base = uint32_t(out.primitives.size());
        uint32_t poly_base = uint32_t(out.polyhedra.size()), mesh_base = uint32_t(out.meshes.size());
        for (Primitive p : t.primitives) {
            if (p.kind == PrimitiveKind::ConvexPolyhedron) p.shape += poly_base;
            if (p.kind == PrimitiveKind::Mesh) p.shape += mesh_base;
            p.input_index += prim_base;
            // Far apart, so objects never overlap (the exactness condition for moving objects).
            p.transform = Affine::translation({8.0 * i, 0, 0}) * p.transform;
            primitives_of[size_t(i)].push_back(uint32_t(out.primitives.size()));
            out.primitives.push_back(p);
        }
        for (TreeNode n : t.nodes) {
            if (n.kind == NodeKind::Leaf) n.primitive += prim_base;
            for (uint32_t& c : n.children) c += node_base;
            out.nodes.push_back(n);
        }
        out.polyhedra.insert(out.polyhedra.end(), t.polyhedra.begin(), t.polyhedra.end());
        out.meshes.insert(out.meshes.end(), t.meshes.begin(), t.meshes.end());
        roots.push_back(t.root + node_base);
    }
    out.root = out.add_operation(NodeKind::Union, roots);
    return out;
}

std::vector<Ray> random_rays(uint64_t seed, const Box& bounds, int count) {
    Rng rng(seed);
    std::vector<Ray> rays;
    Box b = bounds.empty() ? Box{{-1, -1, -1}, {1, 1, 1}} : bounds;
    Vec3 c = b.center();
    double radius = std::max(0.5 * b.diagonal(), 1e-3);
    auto point_in_box = [&] {
        return Vec3{uniform(rng, b.min.x, b.max.x), uniform(rng, b.min.y, b.max.y), uniform(rng, b.min.z, b.max.z)};
    };
    auto unit = [&] {
        Vec3 d{std::normal_distribution<double>()(rng), std::normal_distribution<double>()(rng),
               std::normal_distribution<double>()(rng)};
        return normalize(d);
    };
    for (int i = 0; i < count; ++i) {
        Ray r;
        r.origin = (rng() % 4 == 0) ? point_in_box() : c + unit() * (radius * uniform(rng, 1.05, 3.0));
        r.direction = (rng() % 2 == 0) ? unit() : normalize(point_in_box() - r.origin);
        if (!is_finite(r.direction)) r.direction = {0, 0, 1};
        rays.push_back(r);
    }
    return rays;
}

std::string to_csg_text(const Tree& tree) {
    std::ostringstream out;
    out.precision(17);
    if (tree.empty()) return "// empty\n";
    struct Item {
        uint32_t node;
        int depth;
        bool close;
    };
    std::vector<Item> stack{{tree.root, 0, false}};
    while (!stack.empty()) {
        Item it = stack.back();
        stack.pop_back();
        std::string indent(size_t(it.depth) * 2, ' ');
        if (it.close) {
            out << indent << "}\n";
            continue;
        }
        const TreeNode& n = tree.nodes[it.node];
        if (n.kind != NodeKind::Leaf) {
            out << indent << to_string(n.kind) << "() {\n";
            stack.push_back({it.node, it.depth, true});
            for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back({*c, it.depth + 1, false});
            continue;
        }
        const Primitive& p = tree.primitives[n.primitive];
        out << indent << "multmatrix([";
        for (const auto& row : p.transform.m) out << "[" << row[0] << ", " << row[1] << ", " << row[2] << ", " << row[3] << "], ";
        out << "[0, 0, 0, 1]]) ";
        switch (p.kind) {
            case PrimitiveKind::Box: out << "cube(size = [1, 1, 1]);"; break;
            case PrimitiveKind::Sphere: out << "sphere(r = 1);"; break;
            case PrimitiveKind::Cone: out << "cylinder(h = 1, r1 = " << p.cone_r0 << ", r2 = " << p.cone_r1 << ");"; break;
            case PrimitiveKind::ConvexPolyhedron: {
                out << "/* convex, planes n.x <= d: ";
                for (const Plane& pl : tree.polyhedra[p.shape].planes)
                    out << "[" << pl.normal.x << ", " << pl.normal.y << ", " << pl.normal.z << ", " << pl.offset << "] ";
                out << "*/ cube();";
                break;
            }
            case PrimitiveKind::Mesh: {
                const TriangleMesh& m = tree.meshes[p.shape];
                out << "polyhedron(points = [";
                for (const Vec3& v : m.vertices) out << "[" << v.x << ", " << v.y << ", " << v.z << "], ";
                out << "], faces = [";
                // OpenSCAD lists faces clockwise seen from outside.
                for (const auto& t : m.triangles) out << "[" << t[0] << ", " << t[2] << ", " << t[1] << "], ";
                out << "]);";
                break;
            }
            case PrimitiveKind::Torus:
                out << "rotate_extrude($fn = 96) translate([1, 0, 0]) circle(r = " << p.torus_minor << ", $fn = 48);";
                break;
        }
        out << "  // id " << p.input_index << "\n";
    }
    return out.str();
}

Tree shrink_tree(const Tree& start, const std::function<bool(const Tree&)>& still_fails) {
    Tree best = start;
    bool progress = true;
    while (progress) {
        progress = false;
        // Parent links of the live tree, to splice a node's child into its place.
        std::vector<uint32_t> parent(best.nodes.size(), kNoIndex);
        std::vector<uint32_t> live{best.root};
        for (size_t i = 0; i < live.size(); ++i)
            for (uint32_t c : best.nodes[live[i]].children) parent[c] = live[i], live.push_back(c);
        for (uint32_t n : live) {
            const TreeNode& node = best.nodes[n];
            for (size_t k = 0; k < node.children.size() && !progress; ++k) {
                // Candidate 1: the node becomes its k-th child.
                Tree t = best;
                uint32_t child = node.children[k];
                if (parent[n] == kNoIndex) t.root = child;
                else
                    for (uint32_t& c : t.nodes[parent[n]].children)
                        if (c == n) c = child;
                if (still_fails(t)) {
                    best = std::move(t);
                    progress = true;
                    break;
                }
                // Candidate 2: drop the k-th child (the operation keeps at least one).
                if (node.children.size() > 1) {
                    Tree u = best;
                    u.nodes[n].children.erase(u.nodes[n].children.begin() + long(k));
                    if (still_fails(u)) {
                        best = std::move(u);
                        progress = true;
                    }
                }
            }
            if (progress) break;
        }
    }
    return best;
}

bool same_first_hit(const RayHit& a, const RayHit& b, double rel_tol) {
    if (a.hit() != b.hit()) return false;
    if (!a.hit()) return true;
    // Normals must agree in direction too: a wrong FlipR shows only there.
    return std::fabs(a.t - b.t) <= rel_tol * std::max(1.0, std::fabs(b.t)) && dot(a.normal, b.normal) > 0.99;
}

std::string describe(const Ray& r, const RayHit& a, const RayHit& b) {
    std::ostringstream s;
    s.precision(17);
    s << "ray o=(" << r.origin.x << ", " << r.origin.y << ", " << r.origin.z << ") d=(" << r.direction.x << ", "
      << r.direction.y << ", " << r.direction.z << "): ";
    auto hit = [&](const RayHit& h) {
        if (!h.hit()) return std::string("miss");
        std::ostringstream o;
        o.precision(17);
        o << "t=" << h.t << " id=" << h.id << " n=(" << h.normal.x << ", " << h.normal.y << ", " << h.normal.z << ")";
        return o.str();
    };
    s << hit(a) << " vs " << hit(b);
    return s.str();
}

TempDir::TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "csgray-test-XXXXXX").string();
    path_ = mkdtemp(tmpl.data()) ? tmpl : std::string();
}

TempDir::~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

int run_command(const std::string& command, std::string* output) {
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return -1;
    std::string text;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) text.append(buf, n);
    int status = pclose(pipe);
    if (output) *output = text;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string source_path(const std::string& relative) { return std::string(CSGRAY_SOURCE_DIR) + "/" + relative; }
std::string csgray_binary() { return CSGRAY_BINARY; }

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

void write_file(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

int property_cases(int full) {
    const char* env = std::getenv("CSGRAY_PROPERTY_SCALE");
    double scale = env ? std::atof(env) : 1.0;
    if (!(scale > 0 && scale <= 1)) scale = 1.0;
    return std::max(1, int(full * scale));
}

}  // namespace csgray::test
