// The one translation unit that includes CGAL: Surface_mesh over the exact-constructions kernel
// (Epeck) and Polygon_mesh_processing's corefinement booleans. Intermediate results stay exact,
// so a chain of operations never rounds between steps; only to_triangles() rounds.
#include "ground_truth/exact_mesh.h"

#include "ground_truth/cgal_mesh.h"
#include "ground_truth/nef_fallback.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <iterator>
#include <limits>
#include <unordered_map>

namespace csgray::ground_truth {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using namespace cgal;

// The nearest double of a lazy exact number: its interval when that is already one or two ulps
// wide (almost always), else the exact value. Forcing exact() on every corner of a large result
// costs more than all the booleans together.
double nearest_double(const Kernel::FT& x) {
    const auto& i = x.approx();
    if (i.sup() - i.inf() <= 4 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(i.inf()), std::fabs(i.sup())))
        return CGAL::to_double(i);
    return CGAL::to_double(CGAL::exact(x));
}

// Corefinement splits faces and copies faces between meshes; this visitor (CGAL's documented
// hook for per-face attributes) gives every new face the leaf id of the face it came from.
struct LeafVisitor : PMP::Corefinement::Default_visitor<Mesh> {
    std::shared_ptr<int32_t> splitting = std::make_shared<int32_t>(-1);  // shared: CGAL copies visitors
    void before_subface_creations(FaceIndex f, Mesh& mesh) { *splitting = leaf_map(mesh)[f]; }
    void after_subface_created(FaceIndex f, Mesh& mesh) { leaf_map(mesh)[f] = *splitting; }
    void after_face_copy(FaceIndex from, const Mesh& source, FaceIndex to, Mesh& target) {
        leaf_map(target)[to] = leaf_map(source)[from];
    }
};

using Inexact = CGAL::Exact_predicates_inexact_constructions_kernel;
using DoubleMesh = CGAL::Surface_mesh<Inexact::Point_3>;

std::atomic<size_t> kept_exact{0};

// The mesh's corners rounded to doubles, if the rounded surface is still manifold and free of
// self-intersections (Epick's predicates are exact on doubles; the test is CGAL's box-intersection
// sweep, n log n). Then the lazy numbers' history is dropped: each corner becomes a double again.
bool round_if_valid(Mesh& mesh, const Affine* map = nullptr) {
    std::vector<Inexact::Point_3> rounded;
    rounded.reserve(mesh.number_of_vertices());
    DoubleMesh copy;
    std::unordered_map<uint32_t, DoubleMesh::Vertex_index> index;
    index.reserve(mesh.number_of_vertices());
    for (VertexIndex v : mesh.vertices()) {
        const Kernel::Point_3& p = mesh.point(v);
        Vec3 d{nearest_double(p.x()), nearest_double(p.y()), nearest_double(p.z())};
        if (map) d = map->point(d);
        rounded.emplace_back(d.x, d.y, d.z);
        index[uint32_t(v)] = copy.add_vertex(rounded.back());
    }
    for (FaceIndex f : mesh.faces()) {
        std::array<DoubleMesh::Vertex_index, 3> t;
        int k = 0;
        for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            if (k < 3) t[size_t(k++)] = index[uint32_t(v)];
        if (k != 3 || copy.add_face(t[0], t[1], t[2]) == DoubleMesh::null_face()) return false;
    }
    if (PMP::does_self_intersect(copy)) return false;
    size_t i = 0;
    for (VertexIndex v : mesh.vertices()) {
        const Inexact::Point_3& r = rounded[i++];
        mesh.point(v) = Kernel::Point_3(r.x(), r.y(), r.z());
    }
    return true;
}

// The mesh with the corners that lie at the same point made one; how many were merged. A
// polyhedron() built from separate pieces (BOSL2's vnf_polyhedron of several VNFs) repeats the
// corners the pieces share: by index it is open, as a solid it is closed. OpenSCAD's render
// quantizes the corners before it builds the Nef polyhedron, so it merges them too.
size_t weld_equal_corners(const TriangleMesh& in, TriangleMesh& out) {
    struct Key {
        double x, y, z;
        bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
    };
    struct Hash {
        size_t operator()(const Key& k) const {
            const std::hash<double> h;
            return h(k.x) ^ (h(k.y) * 0x9e3779b97f4a7c15ull) ^ (h(k.z) * 0xc2b2ae3d27d4eb4full);
        }
    };
    std::unordered_map<Key, uint32_t, Hash> first;
    first.reserve(in.vertices.size());
    std::vector<uint32_t> to(in.vertices.size());
    out = {};
    for (size_t i = 0; i < in.vertices.size(); ++i) {
        const Vec3& v = in.vertices[i];
        // +0.0 for -0.0, so that the two zeros are one corner.
        const Key k{v.x + 0.0, v.y + 0.0, v.z + 0.0};
        auto [it, fresh] = first.emplace(k, uint32_t(out.vertices.size()));
        if (fresh) out.vertices.push_back(v);
        to[i] = it->second;
    }
    out.triangles.reserve(in.triangles.size());
    for (const auto& t : in.triangles) out.triangles.push_back({to[t[0]], to[t[1]], to[t[2]]});
    return in.vertices.size() - out.vertices.size();
}

}  // namespace

size_t ExactMesh::kept_exact_count() { return kept_exact.load(); }

struct ExactMesh::Impl {
    Mesh mesh;
    // Set while the solid is held as a Nef polyhedron (after a boolean corefinement refused,
    // until the solid is a 2-manifold again); `mesh` is then stale.
    NefPtr nef;
    Impl() { mesh.add_property_map<FaceIndex, int32_t>(kLeafProperty, -1); }
    NefSolid& as_nef() {
        if (!nef) nef = nef_from_mesh(mesh);
        return *nef;
    }
    // Back to a mesh when the Nef solid is a 2-manifold.
    void settle() {
        if (nef && nef_to_mesh(*nef, mesh)) nef.reset();
    }
};

// No Impl until there are faces: an evaluation stack of a million pending frames stays small.
ExactMesh::ExactMesh() = default;
ExactMesh::~ExactMesh() = default;
ExactMesh::ExactMesh(ExactMesh&&) noexcept = default;
ExactMesh& ExactMesh::operator=(ExactMesh&&) noexcept = default;

bool ExactMesh::empty() const {
    if (!impl_) return true;
    return impl_->nef ? nef_empty(*impl_->nef) : impl_->mesh.number_of_faces() == 0;
}
size_t ExactMesh::face_count() const {
    if (!impl_) return 0;
    return impl_->nef ? nef_face_count(*impl_->nef) : impl_->mesh.number_of_faces();
}
bool ExactMesh::manifold() const { return !impl_ || !impl_->nef; }

Status ExactMesh::from_triangles(const TriangleMesh& in, int32_t leaf_id, const SourceLocation& where,
                                 bool check_self_intersections, ExactMesh& out, std::string* repair) {
    if (repair) repair->clear();
    out = ExactMesh();
    out.impl_ = std::make_unique<Impl>();
    Mesh& mesh = out.impl_->mesh;
    try {
        std::vector<VertexIndex> vertex;
        vertex.reserve(in.vertices.size());
        for (const Vec3& v : in.vertices) {
            if (!is_finite(v)) return Status::error(where, "the tessellated leaf has a non-finite vertex");
            vertex.push_back(mesh.add_vertex(Kernel::Point_3(v.x, v.y, v.z)));
        }
        LeafMap leaf = leaf_map(mesh);
        size_t skipped = 0;
        for (const auto& t : in.triangles) {
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // a sliver of a pole; no area
            // add_face refuses faces that would make the surface non-manifold. OpenSCAD 2021.01's
            // polyhedron builder skips such a face (Polyhedron_incremental_builder_3::test_facet)
            // and goes on; so does this, for a leaf from outside.
            FaceIndex f = mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]);
            if (f == Mesh::null_face()) {
                if (!repair) return Status::error(where, "the leaf's triangles do not form a manifold surface (an edge is used twice the same way)");
                ++skipped;
                continue;
            }
            leaf[f] = leaf_id;
        }
        const std::string skipped_text =
            skipped == 0 ? std::string()
                         : std::to_string(skipped) + (skipped == 1 ? " triangle" : " triangles") +
                               " skipped (each would make the surface non-manifold: an edge used a second time the same way "
                               "or by a third face; a duplicate face, one wound against its neighbours, solids meeting at an "
                               "edge), as OpenSCAD's render skips them";
        if (mesh.number_of_faces() == 0) return Status::success();
        if (!CGAL::is_closed(mesh)) {
            if (!repair) return Status::error(where, "the leaf's surface is not closed (it has border edges)");
            TriangleMesh welded;
            if (const size_t merged = weld_equal_corners(in, welded); merged > 0) {
                // Built again from the welded corners; it has no two corners alike, so this is
                // the last try. Closed now, it is used as OpenSCAD's render uses it.
                const Status st = from_triangles(welded, leaf_id, where, check_self_intersections, out, repair);
                const std::string merged_text = std::to_string(merged) + (merged == 1 ? " corner" : " corners") +
                                                " at the same point as another merged, as OpenSCAD's render merges them";
                *repair = repair->empty() ? merged_text + "; the surface is then closed and is used"
                                          : merged_text + "; then " + *repair;
                return st;
            }
            size_t border = 0;
            for (auto h : mesh.halfedges()) border += mesh.is_border(h);
            // OpenSCAD's render converts each operand of a boolean to a Nef polyhedron; an open
            // one it refuses with this error and goes on without the object.
            *repair = "the mesh is not closed (" + std::to_string(border) + " border edges" +
                      (skipped ? "; " + skipped_text : std::string()) +
                      "): left out of the result, as OpenSCAD's render leaves it out (\"ERROR: The given mesh is not closed! "
                      "Unable to convert to CGAL_Nef_Polyhedron.\")";
            out = ExactMesh();
            return Status::success();
        }
        if (skipped) *repair = skipped_text + "; the rest is closed and is used";
        // Corefinement is undefined on self-intersecting input, so refuse it here with the leaf named.
        if (check_self_intersections && PMP::does_self_intersect(mesh)) {
            // Zero-area triangles count as self-intersections; tessellated caps have them wherever
            // an outline has collinear points (text's straight strokes: GEB.scad's "E"). Flipped or
            // collapsed away, no point of the solid changes; only a true crossing is refused.
            // No repair for a true crossing: OpenSCAD 2021.01's render gives no valid solid for it
            // either (a union with it returns its faces as they are, partly inward, and drops the
            // other operands; a difference stops with a CGAL assertion and keeps the minuend).
            const char* crossing =
                "the leaf's surface intersects itself (OpenSCAD's render gives no valid solid for it either: "
                "its Nef polyhedron breaks the booleans it is in; split it into separate closed polyhedra)";
            if (!PMP::remove_degenerate_faces(mesh)) return Status::error(where, crossing);
            mesh.collect_garbage();
            if (PMP::does_self_intersect(mesh)) return Status::error(where, crossing);
            leaf = leaf_map(mesh);  // faces made by the flips belong to the leaf too
            for (FaceIndex f : mesh.faces()) leaf[f] = leaf_id;
        }
        auto volume = PMP::volume(mesh);
        if (volume == 0) return Status::error(where, "the leaf's surface encloses no volume");
        if (volume < 0) PMP::reverse_face_orientations(mesh);
    } catch (const std::exception& e) {
        return Status::error(where, std::string("CGAL failed on the leaf: ") + e.what());
    }
    return Status::success();
}

Status ExactMesh::from_convex_points(const std::vector<Vec3>& points, int32_t leaf_id, const SourceLocation& where,
                                    ExactMesh& out) {
    out = ExactMesh();
    out.impl_ = std::make_unique<Impl>();
    Mesh& mesh = out.impl_->mesh;
    try {
        std::vector<Kernel::Point_3> exact;
        exact.reserve(points.size());
        for (const Vec3& v : points) {
            if (!is_finite(v)) return Status::error(where, "the polyhedron has a non-finite vertex");
            exact.emplace_back(v.x, v.y, v.z);
        }
        // CGAL's exact hull of the corners: the faces a convex polyhedron's planes leave implicit,
        // triangulated and manifold by construction, however thin its facets.
        if (exact.size() >= 4) CGAL::convex_hull_3(exact.begin(), exact.end(), mesh);
        if (mesh.number_of_faces() < 4 || PMP::volume(mesh) <= 0) return out = ExactMesh(), Status::success();
        // convex_hull_3 clears the mesh, properties included: add the leaf property again.
        LeafMap leaf = mesh.add_property_map<FaceIndex, int32_t>(kLeafProperty, -1).first;
        for (FaceIndex f : mesh.faces()) leaf[f] = leaf_id;
    } catch (const std::exception& e) {
        return Status::error(where, std::string("CGAL failed on the polyhedron: ") + e.what());
    }
    return Status::success();
}

Status ExactMesh::combine(NodeKind op, ExactMesh&& other, bool round_result, bool* used_nef) {
    // Empty operands: the identities, and CGAL need not see them.
    if (op == NodeKind::Union) {
        if (other.empty()) return Status::success();
        if (empty()) return std::swap(impl_, other.impl_), Status::success();
    } else if (op == NodeKind::Intersection) {
        if (empty()) return Status::success();
        if (other.empty()) return *this = ExactMesh(), Status::success();
    } else if (op == NodeKind::Difference) {
        if (empty() || other.empty()) return Status::success();
    }
    if (op == NodeKind::Leaf) return Status::error({}, "internal: combine() on a leaf");
    Mesh& a = impl_->mesh;
    Mesh& b = other.impl_->mesh;
    // Nef polyhedra where corefinement cannot go: an operand already held as one, or a result
    // that is not a 2-manifold (CGAL declines, e.g. solids touching along an edge).
    auto with_nef = [&]() -> Status {
        try {
            nef_combine(impl_->as_nef(), std::move(other.impl_->as_nef()), op);
            impl_->settle();
            if (!impl_->nef && round_result && a.number_of_faces() > 0 && !round_if_valid(a))
                for (VertexIndex v : a.vertices()) CGAL::exact(a.point(v));
        } catch (const std::exception& e) {
            return Status::error({}, std::string("CGAL's Nef polyhedra failed on the ") + to_string(op) + ": " + e.what());
        }
        if (used_nef) *used_nef = true;
        other = ExactMesh();
        return Status::success();
    };
    if (impl_->nef || other.impl_->nef) return with_nef();
    try {
        LeafVisitor visitor;
        auto np1 = CGAL::parameters::visitor(visitor);
        bool ok = false;
        // In place (output = a): a's untouched faces keep their leaf property.
        switch (op) {
            case NodeKind::Union: ok = PMP::corefine_and_compute_union(a, b, a, np1); break;
            case NodeKind::Intersection: ok = PMP::corefine_and_compute_intersection(a, b, a, np1); break;
            case NodeKind::Difference: ok = PMP::corefine_and_compute_difference(a, b, a, np1); break;
            case NodeKind::Leaf: break;
        }
        // CGAL declines when the result would not be a 2-manifold (e.g. solids touching along an
        // edge); both operands are then only corefined, the same solids as before.
        if (!ok) return with_nef();
        a.collect_garbage();
        if (round_result && a.number_of_faces() > 0 && !round_if_valid(a)) {
            // Kept exact, but with each corner's history dropped: exact() evaluates a lazy
            // point once and prunes the construction DAG behind it.
            ++kept_exact;
            for (VertexIndex v : a.vertices()) CGAL::exact(a.point(v));
        }
    } catch (const std::exception& e) {
        // Not the Nef fallback: an exception part way through may leave a and b half corefined,
        // and Nef solids built from them would be wrong without a word.
        return Status::error({}, std::string("CGAL corefinement failed: ") + e.what());
    }
    other = ExactMesh();
    return Status::success();
}

void ExactMesh::transform(const Affine& a) {
    if (empty()) return;
    if (impl_->nef) return nef_transform(*impl_->nef, a);
    Mesh& mesh = impl_->mesh;
    if (round_if_valid(mesh, &a)) return;
    const auto& m = a.m;
    for (VertexIndex v : mesh.vertices()) {
        const Kernel::Point_3 p = mesh.point(v);
        mesh.point(v) = Kernel::Point_3(m[0][0] * p.x() + m[0][1] * p.y() + m[0][2] * p.z() + m[0][3],
                                        m[1][0] * p.x() + m[1][1] * p.y() + m[1][2] * p.z() + m[1][3],
                                        m[2][0] * p.x() + m[2][1] * p.y() + m[2][2] * p.z() + m[2][3]);
    }
}

Status ExactMesh::append(ExactMesh&& other) {
    if (other.empty()) return Status::success();
    if (empty()) {
        std::swap(impl_, other.impl_);
        return Status::success();
    }
    // A Nef solid has no triangle mesh to set beside the other: its union (of apart solids).
    if (impl_->nef || other.impl_->nef) return combine(NodeKind::Union, std::move(other));
    // Surface_mesh's join copies the properties both meshes have: the leaf ids come along.
    impl_->mesh += other.impl_->mesh;
    other = ExactMesh();
    return Status::success();
}

void ExactMesh::corners(std::vector<Vec3>& out) const {
    out.clear();
    if (empty()) return;
    if (impl_->nef) return nef_corners(*impl_->nef, out);
    out.reserve(impl_->mesh.number_of_vertices());
    for (VertexIndex v : impl_->mesh.vertices()) {
        const Kernel::Point_3& p = impl_->mesh.point(v);
        out.push_back({nearest_double(p.x()), nearest_double(p.y()), nearest_double(p.z())});
    }
}

void ExactMesh::to_triangles(TriangleMesh& out, std::vector<int32_t>& face_leaf) const {
    out = TriangleMesh{};
    face_leaf.clear();
    if (empty() || !manifold()) return;
    const Mesh& mesh = impl_->mesh;
    std::unordered_map<uint32_t, uint32_t> index;
    index.reserve(mesh.number_of_vertices());
    for (VertexIndex v : mesh.vertices()) {
        const Kernel::Point_3& p = mesh.point(v);
        index[uint32_t(v)] = uint32_t(out.vertices.size());
        out.vertices.push_back({nearest_double(p.x()), nearest_double(p.y()), nearest_double(p.z())});
    }
    LeafMap leaf = leaf_map(mesh);
    for (FaceIndex f : mesh.faces()) {
        std::array<uint32_t, 3> tri{};
        int k = 0;
        for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            if (k < 3) tri[size_t(k++)] = index[uint32_t(v)];
        out.triangles.push_back(tri);
        face_leaf.push_back(leaf[f]);
    }
}

Status check_rounded_mesh(const TriangleMesh& m, size_t& intersecting_pairs) {
    intersecting_pairs = 0;
    if (m.triangles.empty()) return Status::success();
    // The rounded doubles are what every consumer gets, so they are what is checked: Epick's
    // predicates are exact on double input and far faster than Epeck's lazy intersection points,
    // whose exact evaluation (forced by coplanar neighbours) took seconds per thousand faces.
    try {
        DoubleMesh mesh;
        std::vector<DoubleMesh::Vertex_index> vertex;
        vertex.reserve(m.vertices.size());
        for (const Vec3& v : m.vertices) vertex.push_back(mesh.add_vertex(Inexact::Point_3(v.x, v.y, v.z)));
        for (const auto& t : m.triangles)
            if (mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]) == DoubleMesh::null_face())
                return Status::error({}, "the result is not a manifold surface");
        if (!CGAL::is_closed(mesh)) return Status::error({}, "the result is not closed (it has border edges)");
        std::vector<std::pair<DoubleMesh::Face_index, DoubleMesh::Face_index>> pairs;
        PMP::self_intersections(mesh, std::back_inserter(pairs));
        intersecting_pairs = pairs.size();
    } catch (const std::exception& e) {
        return Status::error({}, std::string("CGAL failed checking the result: ") + e.what());
    }
    return Status::success();
}

}  // namespace csgray::ground_truth
