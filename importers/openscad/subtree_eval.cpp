#include "importers/openscad/subtree_eval.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <unordered_map>
#include <utility>

#include "core/limits.h"
#include "geometry/clipper_2d.h"
#include "geometry/amf_reader.h"
#include "geometry/dxf_reader.h"
#include "geometry/svg_reader.h"
#include "geometry/threemf_reader.h"
#include "geometry/extrude.h"
#include "geometry/hull_3d.h"
#include "geometry/mesh_shadow.h"
#include "geometry/minkowski_3d.h"
#include "geometry/openscad_facets.h"
#include "geometry/shapes_2d.h"
#include "geometry/surface_heightmap.h"
#include "geometry/text_2d.h"
#include "importers/openscad/csg_nodes.h"
#include "importers/openscad/off_reader.h"
#include "importers/openscad/stl_reader.h"

namespace csgray::openscad {

namespace {

namespace fs = std::filesystem;
using geometry::Polygon2d;
using geometry::Vec2;

// Operands of one in-process 3D boolean, parts counted: beyond this it is openscad's.
constexpr size_t kMaxBooleanParts = 64;

struct Part;
bool name_in(std::string_view n, std::initializer_list<std::string_view> names);

// A 3D difference or intersection not meshed yet. projection(cut = true) takes its section from
// the operands' sections by 2D booleans (a section of A - B is A's section minus B's), with no
// CGAL at all; every other consumer meshes it first (materialize). Nesting is bounded
// (kMaxPendingDepth), so the recursions over it stay shallow.
struct PendingBoolean {
    NodeKind op = NodeKind::Difference;
    std::vector<std::vector<Part>> operands;
    uint32_t node = 0;  // its statement, for messages
    uint32_t depth = 1;
};

struct Part {
    TriangleMesh mesh;
    bool convex = false;  // known convex (a primitive's facets, a hull); else checked when needed
    std::unique_ptr<PendingBoolean> pending;  // set: `mesh` stays empty until materialized
};

constexpr uint32_t kMaxPendingDepth = 32;

// One node's result, as OpenSCAD's Geometry: nothing, a Polygon2d or 3D parts (their union).
struct Geometry {
    enum class Dim { Empty, Two, Three };
    Dim dim = Dim::Empty;
    Polygon2d polygon;
    std::vector<Part> parts;
};

// The evaluation stops at the first node csgray cannot evaluate; the whole subtree then goes to
// openscad. Kept apart from errors, which are the model's own.
struct Unsupported {
    bool hit = false;
    std::string what;
};

class Evaluator {
public:
    Evaluator(const Subtree& tree, const InProcessContext& context)
        : tree_(tree), ctx_(context), diag_(context.diag), results_(tree.nodes.size()), parent_(tree.nodes.size(), 0) {
        for (uint32_t i = 0; i < tree.nodes.size(); ++i)
            for (uint32_t c : tree.nodes[i].children) parent_[c] = i;
    }

    Status run(EvaluatedSubtree& out, bool& handled, std::string& unsupported) {
        // Children have larger indices than their parents: downwards is a post-order.
        for (size_t i = tree_.nodes.size(); i-- > 0;) {
            Status st = node(uint32_t(i));
            if (!st.ok) return st;
            if (unsupported_.hit) {
                handled = false;
                unsupported = unsupported_.what;
                return Status::success();
            }
        }
        handled = true;
        Geometry& g = results_[0];
        if (g.dim == Geometry::Dim::Three) {
            if (Status st = materialize(g.parts); !st.ok || unsupported_.hit) {
                handled = st.ok ? false : handled;
                unsupported = unsupported_.what;
                return st;
            }
        }
        out = EvaluatedSubtree{};
        if (g.dim == Geometry::Dim::Two && !g.polygon.empty()) out.kind = EvaluatedSubtree::Kind::TwoD;
        if (g.dim == Geometry::Dim::Three && !g.parts.empty()) {
            out.kind = EvaluatedSubtree::Kind::Solid;
            for (Part& p : g.parts) out.parts.push_back(std::move(p.mesh));
        }
        return Status::success();
    }

private:
    const Subtree& tree_;
    const InProcessContext& ctx_;
    const ReadContext& diag_;
    std::vector<Geometry> results_;
    Unsupported unsupported_;
    uint64_t triangles_ = 0;  // made so far, against limits.mesh_triangles
    std::vector<uint32_t> parent_;  // of each node; the root's is itself

    // The 3D difference or intersection that node i's parts reach unchanged (through groups,
    // colours and transforms), if any: it counts them against kMaxBooleanParts.
    const Statement* boolean_receiving(uint32_t i) const {
        while (i != 0) {
            i = parent_[i];
            const std::string_view n = statement(i).name;
            if (n == "difference" || n == "intersection") return &statement(i);
            if (!name_in(n, {"group", "union", "render", "color", "multmatrix"})) return nullptr;
        }
        return nullptr;
    }

    const Statement& statement(uint32_t i) const { return tree_.nodes[i].statement; }

    Status unsupported(const Statement& s, const std::string& why) {
        unsupported_.hit = true;
        unsupported_.what = "'" + std::string(s.name) + "' at " + std::to_string(s.line) + ":" +
                            std::to_string(s.col) + (why.empty() ? "" : " (" + why + ")");
        return Status::success();
    }

    // Messages of geometry/ functions carry no location; they are the statement's.
    void relay(const Statement& s, Diagnostics& local) {
        for (Diagnostic& d : local) diag_.warn(diag_.at(s), std::move(d.message));
        local.clear();
    }

    Status count_triangles(const Statement& s, size_t added) {
        triangles_ += added;
        return check_mesh_triangles(diag_.limits, triangles_, diag_.at(s));
    }

    // OpenSCAD's applyToChildren: the dimension is the first non-empty child's; children of the
    // other dimension are left out with its warning.
    Geometry::Dim children_dim(uint32_t i) {
        Geometry::Dim dim = Geometry::Dim::Empty;
        for (uint32_t c : tree_.nodes[i].children) {
            const Geometry& g = results_[c];
            if (g.dim == Geometry::Dim::Empty) continue;
            if (dim == Geometry::Dim::Empty) {
                dim = g.dim;
            } else if (g.dim != dim) {
                diag_.warn(diag_.at(statement(c)), "mixing 2D and 3D objects is not supported; this one is ignored, as "
                                                   "OpenSCAD 2021.01 does");
            }
        }
        return dim;
    }
    // The children's polygons, in order (an empty child as an empty polygon: it still empties a
    // difference whose first child it is), or their parts, taken out of the results.
    std::vector<Polygon2d> take_polygons(uint32_t i) {
        std::vector<Polygon2d> out;
        for (uint32_t c : tree_.nodes[i].children) {
            Geometry& g = results_[c];
            if (g.dim == Geometry::Dim::Three) continue;
            out.push_back(std::move(g.polygon));
            g = Geometry{};
        }
        return out;
    }
    std::vector<Part> take_parts(uint32_t i) {
        std::vector<Part> out;
        for (uint32_t c : tree_.nodes[i].children) {
            Geometry& g = results_[c];
            if (g.dim != Geometry::Dim::Three) continue;
            for (Part& p : g.parts) out.push_back(std::move(p));
            g = Geometry{};
        }
        return out;
    }
    // Parts or one polygon, with the other's warnings: union() of the children.
    Geometry take_union(uint32_t i) {
        Geometry g;
        g.dim = children_dim(i);
        if (g.dim == Geometry::Dim::Three) {
            g.parts = take_parts(i);
        } else if (g.dim == Geometry::Dim::Two) {
            Diagnostics local;
            g.polygon = geometry::boolean_2d(geometry::BooleanOp::Union, take_polygons(i), &local);
            relay(statement(i), local);
        }
        return g;
    }

    // Every pending boolean among `parts` meshed by CGAL (operands first); what CGAL refuses
    // makes the subtree openscad's.
    Status materialize(std::vector<Part>& parts) {
        for (Part& p : parts) {
            if (!p.pending) continue;
            PendingBoolean& b = *p.pending;
            std::vector<std::vector<TriangleMesh>> operands;
            for (std::vector<Part>& operand : b.operands) {
                if (Status st = materialize(operand); !st.ok || unsupported_.hit) return st;
                std::vector<TriangleMesh> meshes;
                for (Part& q : operand) meshes.push_back(std::move(q.mesh));
                operands.push_back(std::move(meshes));
            }
            const Statement& s = statement(b.node);
            TriangleMesh mesh;
            // What CGAL's corefinement refuses (operands touching along an edge) openscad's Nef
            // polyhedra may still do.
            if (Status st = ctx_.mesh_boolean(b.op, operands, mesh); !st.ok)
                return unsupported(s, "CGAL corefinement: " + st.message);
            if (Status lim = count_triangles(s, mesh.triangles.size()); !lim.ok) return lim;
            p.pending.reset();
            p.mesh = std::move(mesh);
        }
        // A boolean that came out empty is no part.
        parts.erase(std::remove_if(parts.begin(), parts.end(), [](const Part& p) { return p.mesh.triangles.empty(); }),
                    parts.end());
        return Status::success();
    }
    Status materialize_children(uint32_t i) {
        for (uint32_t c : tree_.nodes[i].children)
            if (results_[c].dim == Geometry::Dim::Three) {
                if (Status st = materialize(results_[c].parts); !st.ok || unsupported_.hit) return st;
            }
        return Status::success();
    }
    // The section at z = 0 of one part: a mesh's loops, or a pending boolean's from its operands'.
    Polygon2d section(const Part& part, Diagnostics& warnings);

    Status node(uint32_t i);
    Status primitive_3d(uint32_t i, const Statement& s);
    Status shape_2d(uint32_t i, const Statement& s);
    Status transform(uint32_t i, const Statement& s);
    Status boolean(uint32_t i, const Statement& s, geometry::BooleanOp op);
    Status hull(uint32_t i, const Statement& s);
    Status minkowski(uint32_t i, const Statement& s);
    Status resize(uint32_t i, const Statement& s);
    Status offset(uint32_t i, const Statement& s);
    Status text(uint32_t i, const Statement& s);
    Status linear_extrude(uint32_t i, const Statement& s);
    Status rotate_extrude(uint32_t i, const Statement& s);
    Status import_file(uint32_t i, const Statement& s);
    Status import_dxf(uint32_t i, const Statement& s, const Arguments& a, const std::string& path);
    Status dxf_profile(const Statement& s, const Arguments& a, const std::string& path, double scale, Polygon2d& out);
    // Both extrusions: the 2D union of the children, with the node's $fn/$fa/$fs and the limits.
    template <class Params>
    Status extrude(uint32_t i, const Statement& s, const Arguments& a, Params p,
                   Status (*make)(const Polygon2d&, const Params&, TriangleMesh&), const Polygon2d* profile = nullptr) {
        const Resolution res = read_resolution(a);
        p.fn = res.fn, p.fs = res.fs, p.fa = res.fa;
        p.limits = diag_.limits;
        Geometry g;
        if (profile) g.dim = Geometry::Dim::Two, g.polygon = *profile;  // a DXF file = instead of children
        else g = take_union(i);
        if (g.dim != Geometry::Dim::Two) {
            results_[i] = Geometry{};
            return Status::success();
        }
        TriangleMesh mesh;
        Status st = make(g.polygon, p, mesh);
        if (!st.ok) return Status::error(diag_.at(s), st.message);
        return add_solid(i, s, std::move(mesh), false);
    }
    Status surface(uint32_t i, const Statement& s);
    Status projection(uint32_t i, const Statement& s);
    std::string resolve(const std::string& file) const {
        fs::path p(file);
        return p.is_absolute() || ctx_.base_dir.empty() ? file : (fs::path(ctx_.base_dir) / p).lexically_normal().string();
    }
    Status add_solid(uint32_t i, const Statement& s, TriangleMesh mesh, bool convex) {
        if (Status lim = count_triangles(s, mesh.triangles.size()); !lim.ok) return lim;
        Geometry& g = results_[i];
        g = Geometry{};
        if (mesh.triangles.empty()) return Status::success();
        g.dim = Geometry::Dim::Three;
        g.parts.push_back(Part{std::move(mesh), convex});
        return Status::success();
    }
    void set_polygon(uint32_t i, Polygon2d polygon) {
        Geometry& g = results_[i];
        g = Geometry{};
        g.dim = Geometry::Dim::Two;  // an empty polygon still counts as 2D for its parent's rules
        g.polygon = std::move(polygon);
    }
};

bool name_in(std::string_view n, std::initializer_list<std::string_view> names) {
    return std::find(names.begin(), names.end(), n) != names.end();
}


std::optional<Vec2> as_vec2(const Value& v) {
    if (v.kind != Value::Kind::Vector || v.items.size() < 2) return std::nullopt;
    if (v.items[0].kind != Value::Kind::Number || v.items[1].kind != Value::Kind::Number) return std::nullopt;
    return Vec2{v.items[0].number, v.items[1].number};
}

std::string text_of(const Arguments& a, std::string_view name, std::string fallback) {
    const Value* v = a.get(name);
    return v && v->kind == Value::Kind::String ? v->text : fallback;
}

// Every point of a mesh through `m`; a mirroring transform turns the triangles round so they
// stay counter-clockwise from outside.
void transform_mesh(TriangleMesh& mesh, const Affine& m) {
    for (Vec3& v : mesh.vertices) v = m.point(v);
    if (m.determinant() < 0)
        for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

// A pending boolean is moved by moving its operands.
void transform_part(Part& part, const Affine& m) {
    if (!part.pending) return transform_mesh(part.mesh, m);
    for (std::vector<Part>& operand : part.pending->operands)
        for (Part& p : operand) transform_part(p, m);
}

Status Evaluator::node(uint32_t i) {
    const Statement& s = statement(i);
    const std::string_view n = s.name;
    if (name_in(n, {"group", "union", "render", "color"})) {
        results_[i] = take_union(i);  // colours below a mesh-making node are lost, as in render()
        return Status::success();
    }
    if (n == "multmatrix") return transform(i, s);
    if (n == "difference") return boolean(i, s, geometry::BooleanOp::Difference);
    if (n == "intersection") return boolean(i, s, geometry::BooleanOp::Intersection);
    if (name_in(n, {"cube", "sphere", "cylinder", "polyhedron"})) return primitive_3d(i, s);
    if (name_in(n, {"square", "circle", "polygon"})) return shape_2d(i, s);
    if (n == "hull") return hull(i, s);
    if (n == "minkowski") return minkowski(i, s);
    if (n == "resize") return resize(i, s);
    if (n == "offset") return offset(i, s);
    if (n == "text") return text(i, s);
    if (n == "linear_extrude") return linear_extrude(i, s);
    if (n == "rotate_extrude") return rotate_extrude(i, s);
    if (n == "import") return import_file(i, s);
    if (n == "surface") return surface(i, s);
    if (n == "projection") return projection(i, s);
    return unsupported(s, "");
}

Status Evaluator::primitive_3d(uint32_t i, const Statement& s) {
    Solid solid;
    Status st = s.name == "cube"       ? read_cube(s, diag_, solid)
                : s.name == "sphere"   ? read_sphere(s, diag_, solid, true)
                : s.name == "cylinder" ? read_cylinder(s, diag_, solid, true)
                                       : read_polyhedron(s, diag_, solid);
    if (!st.ok) return st;
    results_[i] = Geometry{};
    if (solid.empty) return Status::success();
    TriangleMesh mesh;
    bool convex = true;
    if (solid.kind == PrimitiveKind::Box) {
        std::vector<Vec3> corners;
        for (int c = 0; c < 8; ++c) corners.push_back(solid.local.point({double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)}));
        st = geometry::hull_3d(corners, mesh);
    } else if (solid.kind == PrimitiveKind::ConvexPolyhedron) {
        st = geometry::hull_3d(solid.polyhedron.convex.vertices, mesh);
    } else {
        mesh = std::move(solid.polyhedron.mesh);  // a non-convex polyhedron()
        convex = false;
    }
    if (!st.ok) return Status::error(diag_.at(s), st.message);
    return add_solid(i, s, std::move(mesh), convex);
}

Status Evaluator::shape_2d(uint32_t i, const Statement& s) {
    if (s.name == "square") {
        Arguments a(s, {"size", "center"}, {}, diag_);
        Vec2 size{1, 1};
        if (const Value* v = a.get("size")) {
            if (v->kind == Value::Kind::Number) size = {v->number, v->number};
            else if (auto v2 = as_vec2(*v)) size = *v2;
        }
        set_polygon(i, geometry::square_2d(size, a.flag("center")));
        return Status::success();
    }
    if (s.name == "circle") {
        Arguments a(s, {"r"}, {"d"}, diag_);
        const double r = lookup_radius(a, diag_, s, "r", "d").value_or(1);
        const Resolution res = read_resolution(a);
        const int fragments = r > 0 && std::isfinite(r) ? geometry::openscad_fragments(r, res.fn, res.fs, res.fa) : 0;
        if (Status lim = count_triangles(s, uint64_t(std::max(fragments, 0))); !lim.ok) return lim;
        set_polygon(i, geometry::circle_2d(r, fragments));
        return Status::success();
    }
    Arguments a(s, {"points", "paths", "convexity"}, {}, diag_);
    std::vector<Vec2> points;
    const Value* pts = a.get("points");
    if (pts && pts->kind == Value::Kind::Vector) {
        for (const Value& p : pts->items) {
            auto v = as_vec2(p);
            if (!v) return Status::error(diag_.at(p), "polygon point is not a vector of 2 numbers");
            points.push_back(*v);
        }
    }
    std::vector<std::vector<int>> paths;
    const Value* pv = a.get("paths");
    if (pv && pv->kind == Value::Kind::Vector) {
        for (const Value& path : pv->items) {
            std::vector<int> idx;
            if (path.kind == Value::Kind::Vector)
                for (const Value& k : path.items)
                    idx.push_back(k.kind == Value::Kind::Number && std::isfinite(k.number) && std::fabs(k.number) < 2e9
                                      ? int(k.number)
                                      : -1);
            paths.push_back(std::move(idx));
        }
    }
    Diagnostics local;
    Polygon2d poly;
    Status st = geometry::polygon_2d(points, paths, poly, &local);
    relay(s, local);
    if (!st.ok) return Status::error(diag_.at(s), st.message);
    // OpenSCAD sanitizes every polygon() leaf (its outlines may cross or wind either way).
    set_polygon(i, geometry::sanitize_2d(poly, &local));
    relay(s, local);
    return Status::success();
}

Status Evaluator::transform(uint32_t i, const Statement& s) {
    Affine m;
    Status st = read_multmatrix(s, diag_, m);
    if (!st.ok) return st;
    Geometry g = take_union(i);
    if (g.dim == Geometry::Dim::Three) {
        if (!is_invertible(m)) {
            diag_.warn(diag_.at(s), "multmatrix is singular; its children are empty, as in OpenSCAD");
            g = Geometry{};
        }
        for (Part& p : g.parts) transform_part(p, m);
    } else if (g.dim == Geometry::Dim::Two) {
        const double det = m.m[0][0] * m.m[1][1] - m.m[0][1] * m.m[1][0];
        if (det == 0 || !std::isfinite(det)) {
            diag_.warn(diag_.at(s), "scaling a 2D object with 0 removes it, as in OpenSCAD");
            g.polygon = Polygon2d{};
        } else {
            for (auto& o : g.polygon.outlines)
                for (Vec2& v : o.points)
                    v = {m.m[0][0] * v.x + m.m[0][1] * v.y + m.m[0][3], m.m[1][0] * v.x + m.m[1][1] * v.y + m.m[1][3]};
            // A mirror turns a sanitized polygon's outlines the wrong way round; OpenSCAD
            // sanitizes it again.
            if (g.polygon.sanitized && det < 0) {
                Diagnostics local;
                g.polygon.sanitized = false;
                for (auto& o : g.polygon.outlines) std::reverse(o.points.begin(), o.points.end());
                g.polygon = geometry::sanitize_2d(g.polygon, &local);
                relay(s, local);
            }
        }
    }
    results_[i] = std::move(g);
    return Status::success();
}

Status Evaluator::boolean(uint32_t i, const Statement& s, geometry::BooleanOp op) {
    const Geometry::Dim dim = children_dim(i);
    if (dim == Geometry::Dim::Three) {
        if (!ctx_.mesh_boolean) return unsupported(s, "a 3D " + std::string(s.name) + " below a node that needs its mesh");
        // An empty child still counts (it empties a difference it starts, an intersection).
        auto pending = std::make_unique<PendingBoolean>();
        pending->op = op == geometry::BooleanOp::Difference ? NodeKind::Difference : NodeKind::Intersection;
        pending->node = i;
        size_t parts = 0;
        for (uint32_t c : tree_.nodes[i].children) {
            Geometry& g = results_[c];
            if (g.dim == Geometry::Dim::Two) continue;
            for (const Part& p : g.parts) {
                if (p.pending) pending->depth = std::max(pending->depth, p.pending->depth + 1);
                ++parts;
            }
            pending->operands.push_back(std::move(g.parts));
            g = Geometry{};
        }
        // Each part is one more corefinement: a Minkowski sum's thousand hulls would take CGAL
        // longer than openscad's own Nef polyhedra, so such a boolean is left to openscad.
        if (parts > kMaxBooleanParts)
            return unsupported(s, "a 3D " + std::string(s.name) + " of " + std::to_string(parts) + " parts");
        Geometry& g = results_[i];
        g = Geometry{};
        g.dim = Geometry::Dim::Three;
        g.parts.push_back(Part{});
        g.parts.back().pending = std::move(pending);
        if (g.parts.back().pending->depth > kMaxPendingDepth) return materialize(g.parts);
        return Status::success();
    }
    if (dim == Geometry::Dim::Empty) {
        results_[i] = Geometry{};
        return Status::success();
    }
    Diagnostics local;
    Polygon2d p = geometry::boolean_2d(op, take_polygons(i), &local);
    relay(s, local);
    set_polygon(i, std::move(p));
    return Status::success();
}

Status Evaluator::hull(uint32_t i, const Statement& s) {
    const Geometry::Dim dim = children_dim(i);
    if (dim == Geometry::Dim::Two) {
        set_polygon(i, geometry::hull_2d(take_polygons(i)));
        return Status::success();
    }
    if (dim != Geometry::Dim::Three) {
        results_[i] = Geometry{};
        return Status::success();
    }
    if (Status st = materialize_children(i); !st.ok || unsupported_.hit) return st;
    std::vector<Vec3> points;
    for (const Part& p : take_parts(i)) points.insert(points.end(), p.mesh.vertices.begin(), p.mesh.vertices.end());
    TriangleMesh mesh;
    Status st = geometry::hull_3d(points, mesh);
    if (!st.ok) return Status::error(diag_.at(s), "hull: " + st.message);
    return add_solid(i, s, std::move(mesh), true);
}

Status Evaluator::minkowski(uint32_t i, const Statement& s) {
    const Geometry::Dim dim = children_dim(i);
    if (dim == Geometry::Dim::Two) {
        Diagnostics local;
        Polygon2d p = geometry::minkowski_2d(take_polygons(i), &local);
        relay(s, local);
        set_polygon(i, std::move(p));
        return Status::success();
    }
    if (dim != Geometry::Dim::Three) {
        results_[i] = Geometry{};
        return Status::success();
    }
    // Folded over the children as OpenSCAD does, part by part (the sum distributes over the
    // union): two convex parts give the hull of their vertex sums; a part that is not convex with a
    // convex one gives minkowski_with_convex's parts. Two non-convex parts would need CGAL's
    // convex decomposition, which is openscad's to run.
    if (Status st = materialize_children(i); !st.ok || unsupported_.hit) return st;
    std::vector<std::vector<Part>> children;
    for (uint32_t c : tree_.nodes[i].children) {
        Geometry& g = results_[c];
        if (g.dim != Geometry::Dim::Three || g.parts.empty()) continue;
        for (Part& p : g.parts) p.convex = p.convex || geometry::is_convex(p.mesh);
        children.push_back(std::move(g.parts));
        g = Geometry{};
    }
    results_[i] = Geometry{};
    if (children.empty()) return Status::success();
    // A sum whose parts a 3D boolean above would refuse (more than kMaxBooleanParts) is openscad's
    // before its hulls are made: NopSCADlib's offset_3D spent minutes of qhull here, then handed
    // the subtree over anyway.
    const Statement* receiver = children.size() == 2 ? boolean_receiving(i) : nullptr;
    if (receiver) {
        // Each pair gives one hull if both are convex, else one per triangle of the other plus it.
        uint64_t parts = 0;
        for (const Part& a : children[0])
            for (const Part& b : children[1])
                parts += a.convex && b.convex ? 1 : 1 + (a.convex ? b.mesh.triangles.size() : a.mesh.triangles.size());
        if (parts > kMaxBooleanParts)
            return unsupported(s, "a sum of " + std::to_string(parts) + " parts, for the 3D " + std::string(receiver->name) +
                                      " at " + std::to_string(receiver->line) + ":" + std::to_string(receiver->col));
    }
    std::vector<Part> current = std::move(children[0]);
    for (size_t c = 1; c < children.size(); ++c) {
        std::vector<Part> next;
        for (const Part& a : current)
            for (const Part& b : children[c]) {
                std::vector<TriangleMesh> sums;
                Status st;
                bool first_convex = true;  // whether sums[0] is convex (minkowski_with_convex's is not)
                if (a.convex && b.convex) {
                    st = geometry::minkowski_3d({{a.mesh}, {b.mesh}}, sums);
                } else if (a.convex || b.convex) {
                    st = geometry::minkowski_with_convex(a.convex ? b.mesh : a.mesh, a.convex ? a.mesh : b.mesh, sums);
                    first_convex = false;
                } else {
                    return unsupported(s, "two children that are not convex");
                }
                if (!st.ok) return Status::error(diag_.at(s), st.message);
                for (size_t k = 0; k < sums.size(); ++k) {
                    if (Status lim = count_triangles(s, sums[k].triangles.size()); !lim.ok) return lim;
                    next.push_back(Part{std::move(sums[k]), k > 0 || first_convex});
                }
            }
        current = std::move(next);
    }
    if (!current.empty()) results_[i].dim = Geometry::Dim::Three;
    results_[i].parts = std::move(current);
    return Status::success();
}

// OpenSCAD's resize (PolySet::resize, Polygon2d::resize, CGAL_Nef_polyhedron::resize): a scale
// about the origin from the child's bounds, per axis `newsize / size` where newsize > 0, the
// axes with auto and no newsize by the ratio of the largest newsize.
Status Evaluator::resize(uint32_t i, const Statement& s) {
    Arguments a(s, {"newsize", "auto"}, {"convexity"}, diag_);
    double newsize[3] = {0, 0, 0};
    bool autosize[3] = {false, false, false};
    if (const Value* v = a.get("newsize")) {
        if (v->kind == Value::Kind::Number) newsize[0] = newsize[1] = newsize[2] = v->number;
        for (size_t k = 0; v->kind == Value::Kind::Vector && k < std::min<size_t>(3, v->items.size()); ++k)
            if (v->items[k].kind == Value::Kind::Number) newsize[k] = v->items[k].number;
    }
    if (const Value* v = a.get("auto")) {
        if (v->kind == Value::Kind::Bool) autosize[0] = autosize[1] = autosize[2] = v->boolean;
        for (size_t k = 0; v->kind == Value::Kind::Vector && k < std::min<size_t>(3, v->items.size()); ++k)
            autosize[k] = (v->items[k].kind == Value::Kind::Bool && v->items[k].boolean) ||
                          (v->items[k].kind == Value::Kind::Number && v->items[k].number != 0);
    }
    if (Status st = materialize_children(i); !st.ok || unsupported_.hit) return st;
    Geometry g = take_union(i);
    const int dims = g.dim == Geometry::Dim::Three ? 3 : 2;
    Box bounds;
    if (g.dim == Geometry::Dim::Three) {
        for (const Part& p : g.parts)
            for (const Vec3& v : p.mesh.vertices) bounds.expand(v);
    } else if (g.dim == Geometry::Dim::Two) {
        for (const auto& o : g.polygon.outlines)
            for (const Vec2& v : o.points) bounds.expand(Vec3{v.x, v.y, 0});
    }
    if (g.dim == Geometry::Dim::Empty || bounds.empty()) {
        results_[i] = std::move(g);
        return Status::success();
    }
    const Vec3 size = bounds.extent();
    double scale[3] = {1, 1, 1};
    int largest = 0;
    for (int k = 0; k < dims; ++k) {
        if (newsize[k] > 0) {
            if (size[k] == 0) {
                diag_.warn(diag_.at(s), "resize in the direction normal to a flat object is not implemented; "
                                        "left as it is, as OpenSCAD does");
                results_[i] = std::move(g);
                return Status::success();
            }
            scale[k] = newsize[k] / size[k];
        }
        if (newsize[k] > newsize[largest]) largest = k;
    }
    const double autoscale = newsize[largest] > 0 ? newsize[largest] / size[largest] : 1;
    for (int k = 0; k < dims; ++k)
        if (autosize[k] && !(newsize[k] > 0)) scale[k] = autoscale;
    if (g.dim == Geometry::Dim::Three) {
        const Affine m = Affine::scaling({scale[0], scale[1], scale[2]});
        for (Part& p : g.parts) transform_part(p, m);
    } else {
        for (auto& o : g.polygon.outlines)
            for (Vec2& v : o.points) v = {v.x * scale[0], v.y * scale[1]};
    }
    results_[i] = std::move(g);
    return Status::success();
}

Status Evaluator::offset(uint32_t i, const Statement& s) {
    Arguments a(s, {}, {"r", "delta", "chamfer"}, diag_);
    double delta = 1;
    geometry::OffsetJoin join = geometry::OffsetJoin::Round;
    if (auto r = a.number("r")) {
        delta = *r;
    } else if (auto d = a.number("delta")) {
        delta = *d;
        join = a.flag("chamfer") ? geometry::OffsetJoin::Square : geometry::OffsetJoin::Miter;
    }
    const Resolution res = read_resolution(a);
    Geometry g = take_union(i);
    if (g.dim != Geometry::Dim::Two) {
        results_[i] = Geometry{};
        if (g.dim == Geometry::Dim::Three) diag_.warn(diag_.at(s), "offset() of 3D geometry makes nothing, as in OpenSCAD");
        return Status::success();
    }
    Diagnostics local;
    Polygon2d p = geometry::offset_2d(g.polygon, delta, join, geometry::kOffsetMiterLimit,
                                      geometry::offset_arc_tolerance(delta, res.fn, res.fs, res.fa), &local);
    relay(s, local);
    set_polygon(i, std::move(p));
    return Status::success();
}

Status Evaluator::text(uint32_t i, const Statement& s) {
    Arguments a(s, {"text", "size", "font"}, {"spacing", "direction", "language", "script", "halign", "valign"}, diag_);
    geometry::TextParams p;
    p.text = text_of(a, "text", "");
    p.size = a.number("size").value_or(10);
    p.font = text_of(a, "font", "");
    p.spacing = a.number("spacing").value_or(1);
    p.direction = text_of(a, "direction", "");
    p.language = text_of(a, "language", "en");
    p.script = text_of(a, "script", "");  // the export leaves it out when the text has none
    p.halign = text_of(a, "halign", "left");
    p.valign = text_of(a, "valign", "baseline");
    const Resolution res = read_resolution(a);
    p.fn = res.fn, p.fa = res.fa, p.fs = res.fs;
    std::vector<Polygon2d> glyphs;
    std::vector<std::string> messages;
    Status st = geometry::text_2d_glyphs(p, glyphs, &messages);
    for (std::string& m : messages) diag_.warn(diag_.at(s), std::move(m));
    if (!st.ok) return Status::error(diag_.at(s), "text: " + st.message);
    // OpenSCAD unions the glyphs at once, non-zero fill, each glyph's own winding kept (its
    // DrawingCallback marks them sanitized): TrueType's outer contours run clockwise, so they
    // must not be turned round as an unsanitized polygon would be.
    for (Polygon2d& g : glyphs) g.sanitized = true;
    if (glyphs.empty()) {
        set_polygon(i, Polygon2d{});
        return Status::success();
    }
    glyphs.push_back(Polygon2d{{}, true});  // even one glyph goes through the union, as in OpenSCAD
    Diagnostics local;
    Polygon2d u = geometry::boolean_2d(geometry::BooleanOp::Union, glyphs, &local);
    relay(s, local);
    set_polygon(i, std::move(u));
    return Status::success();
}

Status Evaluator::linear_extrude(uint32_t i, const Statement& s) {
    Arguments a(s, {"height"}, {"center", "convexity", "twist", "slices", "scale", "file", "layer", "origin", "timestamp"}, diag_);
    geometry::LinearExtrude p;
    p.height = a.number("height").value_or(100);
    p.center = a.flag("center");
    p.twist = a.number("twist").value_or(0);
    p.slices = int(std::clamp(a.number("slices").value_or(0), -1.0, 2e9));
    if (const Value* v = a.get("scale")) {
        if (v->kind == Value::Kind::Number) p.scale = {v->number, v->number};
        else if (auto v2 = as_vec2(*v)) p.scale = *v2;
    }
    if (a.get("file")) {  // OpenSCAD reads the DXF at the top's x scale
        Polygon2d profile;
        if (Status st = dxf_profile(s, a, resolve(text_of(a, "file", "")), p.scale.x, profile); !st.ok) return st;
        return extrude(i, s, a, p, geometry::linear_extrude_mesh, &profile);
    }
    return extrude(i, s, a, p, geometry::linear_extrude_mesh);
}

Status Evaluator::rotate_extrude(uint32_t i, const Statement& s) {
    Arguments a(s, {}, {"angle", "convexity", "file", "layer", "origin", "scale", "timestamp"}, diag_);
    geometry::RotateExtrude p;
    p.angle = a.number("angle").value_or(360);
    if (a.get("file")) {
        double scale = a.number("scale").value_or(1);
        if (!(scale > 0)) scale = 1;
        Polygon2d profile;
        if (Status st = dxf_profile(s, a, resolve(text_of(a, "file", "")), scale, profile); !st.ok) return st;
        return extrude(i, s, a, p, geometry::rotate_extrude_mesh, &profile);
    }
    return extrude(i, s, a, p, geometry::rotate_extrude_mesh);
}

Status Evaluator::import_file(uint32_t i, const Statement& s) {
    Arguments a(s, {"file"}, {"layer", "origin", "scale", "convexity", "timestamp", "center", "dpi", "id"}, diag_);
    const std::string file = text_of(a, "file", "");
    std::string ext = fs::path(file).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    TriangleMesh mesh;
    Status st;
    if (ext == ".stl") {
        StlReadOptions o;
        o.limits = diag_.limits;
        st = read_stl_file(resolve(file), mesh, o);
    } else if (ext == ".off") {
        OffReadOptions o;
        o.limits = diag_.limits;
        st = read_off_file(resolve(file), mesh, o);
    } else if (ext == ".dxf") {
        return import_dxf(i, s, a, resolve(file));
    } else if (ext == ".amf" || ext == ".3mf") {
        std::vector<TriangleMesh> objects;
        Diagnostics local;
        st = ext == ".3mf" ? geometry::read_3mf_file(resolve(file), diag_.limits, objects)
                           : geometry::read_amf_file(resolve(file), diag_.limits, objects, &local);
        for (Diagnostic& d : local) diag_.warn(d.where.file.empty() ? diag_.at(s) : d.where, std::move(d.message));
        if (!st.ok) return Status::error(diag_.at(s), "import: " + st.to_string());
        results_[i] = Geometry{};
        for (TriangleMesh& m : objects) {  // several objects: their union, as parts
            if (Status lim = count_triangles(s, m.triangles.size()); !lim.ok) return lim;
            results_[i].dim = Geometry::Dim::Three;
            results_[i].parts.push_back(Part{std::move(m), false});
        }
        return Status::success();
    } else if (ext == ".svg") {
        geometry::SvgOptions o;
        o.dpi = a.number("dpi").value_or(72);
        if (!(o.dpi >= 0.001)) o.dpi = 72;  // as ImportNode's instantiation makes it
        o.center = a.flag("center");
        o.limits = diag_.limits;
        Polygon2d poly;
        Diagnostics local;
        st = geometry::read_svg_file(resolve(file), o, poly, &local);
        for (Diagnostic& d : local) diag_.warn(d.where.file.empty() ? diag_.at(s) : d.where, std::move(d.message));
        if (!st.ok) return Status::error(diag_.at(s), "import: " + st.to_string());
        set_polygon(i, std::move(poly));
        return Status::success();
    } else {
        return unsupported(s, "import of " + (ext.empty() ? std::string("a file without extension") : ext));
    }
    if (!st.ok) return Status::error(diag_.at(s), "import: " + st.to_string());
    return add_solid(i, s, std::move(mesh), false);
}

// OpenSCAD's ImportNode for a DXF: its reader's outlines, sanitized as every 2D leaf is.
Status Evaluator::import_dxf(uint32_t i, const Statement& s, const Arguments& a, const std::string& path) {
    double scale = a.number("scale").value_or(1);
    if (!(scale > 0)) scale = 1;  // as ImportNode's instantiation makes it
    Polygon2d poly;
    if (Status st = dxf_profile(s, a, path, scale, poly); !st.ok) return st;
    set_polygon(i, std::move(poly));
    return Status::success();
}

// The sanitized outlines of the DXF `path` with the node's layer, origin and $fn/$fa/$fs.
Status Evaluator::dxf_profile(const Statement& s, const Arguments& a, const std::string& path, double scale,
                              Polygon2d& out) {
    geometry::DxfOptions o;
    o.layer = text_of(a, "layer", "");
    if (const Value* v = a.get("origin"))
        if (auto origin = as_vec2(*v); origin && std::isfinite(origin->x) && std::isfinite(origin->y))
            o.origin_x = origin->x, o.origin_y = origin->y;
    o.scale = scale;
    const Resolution res = read_resolution(a);
    o.fn = res.fn, o.fs = res.fs, o.fa = res.fa;
    o.limits = diag_.limits;
    Polygon2d poly;
    Diagnostics local;
    Status st = geometry::read_dxf_file(path, o, poly, &local);
    for (Diagnostic& d : local) diag_.warn(d.where.file.empty() ? diag_.at(s) : d.where, std::move(d.message));
    local.clear();
    if (!st.ok) return Status::error(diag_.at(s), std::string(s.name) + ": " + st.to_string());
    out = geometry::sanitize_2d(poly, &local);
    relay(s, local);
    return Status::success();
}

Status Evaluator::surface(uint32_t i, const Statement& s) {
    Arguments a(s, {"file", "center", "convexity"}, {"invert", "timestamp"}, diag_);
    geometry::SurfaceOptions o;
    o.center = a.flag("center");
    o.invert = a.flag("invert");
    o.limits = diag_.limits;
    TriangleMesh mesh;
    Diagnostics local;
    Status st = geometry::read_surface_file(resolve(text_of(a, "file", "")), o, mesh, &local);
    for (Diagnostic& d : local) diag_.warn(d.where.file.empty() ? diag_.at(s) : d.where, std::move(d.message));
    if (!st.ok) return Status::error(diag_.at(s), "surface: " + st.to_string());
    return add_solid(i, s, std::move(mesh), false);
}

// The outlines where the plane z = 0 cuts a closed mesh, as loops of the points where its edges
// cross the plane (a vertex on the plane counts as below it). Each triangle the plane crosses adds
// one segment between two edge crossings; chained by the edges, the segments close into loops.
std::vector<geometry::Outline2d> slice_at_zero(const TriangleMesh& mesh) {
    auto edge_key = [](uint32_t a, uint32_t b) { return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a; };
    std::unordered_map<uint64_t, uint64_t> next;  // segment: the crossing edge it starts at -> the one it ends at
    std::unordered_map<uint64_t, Vec2> point;
    for (const auto& t : mesh.triangles) {
        uint64_t from = 0, to = 0;
        int found = 0;
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = t[k], b = t[(k + 1) % 3];
            const Vec3 &pa = mesh.vertices[a], &pb = mesh.vertices[b];
            const bool above_a = pa.z > 0, above_b = pb.z > 0;
            if (above_a == above_b) continue;
            const uint64_t key = edge_key(a, b);
            if (!point.count(key)) {
                const double u = pa.z / (pa.z - pb.z);
                point[key] = Vec2{pa.x + (pb.x - pa.x) * u, pa.y + (pb.y - pa.y) * u};
            }
            // Around the triangle, the edge going up starts the segment, the one going down ends it.
            if (!above_a) from = key;
            else to = key;
            ++found;
        }
        if (found == 2) next[from] = to;
    }
    std::vector<geometry::Outline2d> loops;
    while (!next.empty()) {
        geometry::Outline2d loop;
        const uint64_t start = next.begin()->first;
        uint64_t at = start;
        bool closed = false;
        while (true) {
            auto it = next.find(at);
            if (it == next.end()) break;
            loop.points.push_back(point[at]);
            at = it->second;
            next.erase(it);
            if (at == start) {
                closed = true;
                break;
            }
        }
        if (closed && loop.points.size() >= 3) loops.push_back(std::move(loop));
    }
    return loops;
}

Polygon2d Evaluator::section(const Part& part, Diagnostics& warnings) {
    if (part.pending) {
        std::vector<Polygon2d> operands;
        for (const std::vector<Part>& operand : part.pending->operands) {
            std::vector<Polygon2d> pieces;
            for (const Part& p : operand) pieces.push_back(section(p, warnings));
            // One piece is already sanitized; several are one operand, their union.
            if (pieces.size() == 1) {
                operands.push_back(std::move(pieces[0]));
                continue;
            }
            Polygon2d joined = geometry::boolean_2d(geometry::BooleanOp::Union, pieces, &warnings);
            geometry::restore_exact_points(joined, pieces);
            operands.push_back(std::move(joined));
        }
        // OpenSCAD cuts the exact boolean; Clipper's result is on its grid, so the corners the
        // operands' sections already had get their exact places back.
        Polygon2d result = geometry::boolean_2d(part.pending->op == NodeKind::Difference ? geometry::BooleanOp::Difference
                                                                                       : geometry::BooleanOp::Intersection,
                                                operands, &warnings);
        geometry::restore_exact_points(result, operands);
        return result;
    }
    // OpenSCAD's section is exact (a Nef polyhedron cut by the plane), never on Clipper's grid:
    // a closed mesh's loops do not cross and wind one way round the solid and the other round
    // its holes, so they only need turning so that the outermost runs counter-clockwise.
    Polygon2d piece;
    piece.outlines = slice_at_zero(part.mesh);
    double largest = 0;
    for (const auto& o : piece.outlines) {
        const double area = geometry::signed_area_2d(Polygon2d{{o}, false});
        if (std::fabs(area) > std::fabs(largest)) largest = area;
    }
    if (largest < 0)
        for (auto& o : piece.outlines) std::reverse(o.points.begin(), o.points.end());
    piece.sanitized = true;
    return piece;
}

// projection(): OpenSCAD's projectionNoCut unions every face of the child's mesh projected onto
// z = 0, each turned counter-clockwise (its fromPolygon2d turns unsanitized outlines up), with
// the non-zero rule (here from the loops those faces make, the same region: mesh_shadow.h);
// projectionCut is the section at z = 0. The child here is a union of parts: the projection of
// a union is the union of the parts' projections, and so is the section, so neither needs the
// union itself; a section does not need a 3D boolean's mesh either (section()).
Status Evaluator::projection(uint32_t i, const Statement& s) {
    Arguments a(s, {}, {"cut", "convexity"}, diag_);
    const bool cut = a.flag("cut");
    const Geometry::Dim dim = children_dim(i);
    if (dim != Geometry::Dim::Three) {
        results_[i] = Geometry{};
        if (dim == Geometry::Dim::Two) diag_.warn(diag_.at(s), "projection() of 2D geometry makes nothing, as in OpenSCAD");
        return Status::success();
    }
    if (!cut)
        if (Status st = materialize_children(i); !st.ok || unsupported_.hit) return st;
    std::vector<Polygon2d> pieces;
    Diagnostics local;
    for (const Part& part : take_parts(i)) {
        Polygon2d piece;
        if (cut) {
            piece = section(part, local);
        } else {
            piece.outlines = geometry::mesh_shadow_loops(part.mesh);
            piece.sanitized = true;  // as they are: the non-zero union below fills them (mesh_shadow.h)
        }
        if (!piece.empty()) pieces.push_back(std::move(piece));
    }
    // Faces projected always go through the union (OpenSCAD's), a single section does not.
    if (pieces.size() == 1 && !cut) pieces.push_back(Polygon2d{{}, true});
    Polygon2d result = geometry::boolean_2d(geometry::BooleanOp::Union, pieces, &local);
    relay(s, local);
    set_polygon(i, std::move(result));
    return Status::success();
}

}  // namespace

Status evaluate_in_process(const Subtree& tree, const InProcessContext& context, EvaluatedSubtree& out,
                           bool& handled, std::string& unsupported) {
    handled = false;
    if (tree.nodes.empty()) return Status::success();
    Evaluator e(tree, context);
    return e.run(out, handled, unsupported);
}

}  // namespace csgray::openscad
