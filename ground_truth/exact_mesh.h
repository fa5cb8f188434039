// A solid held in CGAL's exact kernel between boolean operations, behind a pimpl so that only
// exact_mesh.cpp includes CGAL (each CGAL translation unit costs a minute and 2-3 GB to compile).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::ground_truth {

class ExactMesh {
public:
    ExactMesh();
    ~ExactMesh();
    ExactMesh(ExactMesh&&) noexcept;
    ExactMesh& operator=(ExactMesh&&) noexcept;

    // A closed, outward-oriented, self-intersection-free triangle mesh whose every face came from
    // the leaf `leaf_id`; anything else is an error located at `where`. An inward mesh is turned.
    // The self-intersection test (costly) can be skipped for tessellations made by construction.
    // With `repair` (a polyhedron() or import()ed leaf), what OpenSCAD 2021.01's render does
    // instead of an error: triangles that would make the surface non-manifold are skipped, and a
    // leaf still not closed is left out (`out` empty); `*repair` then says what was done (empty
    // when nothing was). A self-intersecting leaf stays an error (openscad has no valid solid).
    static Status from_triangles(const TriangleMesh& mesh, int32_t leaf_id, const SourceLocation& where,
                                 bool check_self_intersections, ExactMesh& out, std::string* repair = nullptr);

    // The convex hull of a convex polyhedron's corners (world space); a flat or empty set of
    // corners gives an empty solid.
    static Status from_convex_points(const std::vector<Vec3>& points, int32_t leaf_id, const SourceLocation& where,
                                     ExactMesh& out);

    bool empty() const;
    size_t face_count() const;
    // this = this (op) other, by corefinement; face leaf ids are carried into the result.
    // With `round_result`, the result's corners are then rounded to doubles if that leaves it
    // free of self-intersections (checked with exact predicates on the doubles), else kept
    // exact: the next corefinement then starts from doubles instead of a growing chain of lazy
    // exact numbers (the chain is what made long sequences of booleans slow).
    // Where corefinement refuses (a result that is not a 2-manifold: operands touching along an
    // edge) the boolean is done with CGAL's Nef polyhedra, as OpenSCAD 2021.01 does every boolean,
    // and `*used_nef` set; the solid stays a Nef polyhedron until a later boolean makes it a
    // 2-manifold again (manifold()).
    Status combine(NodeKind op, ExactMesh&& other, bool round_result = false, bool* used_nef = nullptr);
    // False while the solid is a Nef polyhedron that is not a 2-manifold (no triangle mesh).
    bool manifold() const;
    // this = this + other for solids known to be apart (no common point): the meshes side by side
    // (a Nef solid's union, whose failure is returned).
    Status append(ExactMesh&& other);
    // The corners, rounded to doubles (for separation tests).
    void corners(std::vector<Vec3>& out) const;
    // this = a(this) for an affine map with positive determinant: the corners mapped in doubles
    // when the mapped mesh is checked free of self-intersections, else mapped exactly.
    void transform(const Affine& a);
    // How many combine() calls kept their result exact because rounding would fold it.
    static size_t kept_exact_count();
    // Vertices rounded to double; per triangle the leaf id it came from.
    void to_triangles(TriangleMesh& mesh, std::vector<int32_t>& face_leaf) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The rounded result is a closed 2-manifold (else an error); `intersecting_pairs` counts face
// pairs that intersect once rounded to doubles (exact predicates on the doubles). CGAL's
// corefinement keeps valid operands valid and every leaf is checked or simple by construction,
// but rounding the corners of thin slivers can fold them by an ulp.
Status check_rounded_mesh(const TriangleMesh& mesh, size_t& intersecting_pairs);

}  // namespace csgray::ground_truth
