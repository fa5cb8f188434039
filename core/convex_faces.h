// A convex polyhedron's faces rebuilt from its planes and vertices, for formats that describe
// solids by faces (OpenSCAD's polyhedron): the tree keeps half-spaces, not faces.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/tree.h"

namespace csgray {

struct PolygonSoup {
    std::vector<Vec3> points;                  // the distinct vertices
    std::vector<std::vector<uint32_t>> faces;  // counter-clockwise seen from outside
};

// A vertex belongs to a face when it lies within a small tolerance of the face's plane (the same
// relative tolerance the .csg reader uses to call a polyhedron convex); planes touching fewer
// than 3 vertices bound nothing and give no face.
PolygonSoup convex_faces(const ConvexPolyhedron& poly);
// The same with another tolerance, relative to the polyhedron's size.
PolygonSoup convex_faces(const ConvexPolyhedron& poly, double relative_tolerance);

// The polyhedron's own triangles where it has them, else its faces rebuilt from the planes and
// fanned into triangles, for tracing a many-faced polyhedron through a mesh BVH;
// nullopt unless every edge joins exactly two faces in opposite directions (vertices that do not
// match the planes), so a caller can fall back to the half-spaces rather than trace a leaky mesh.
// Tried with a tight tolerance first: at the reader's tolerance a corner of a nearly coplanar
// neighbour (fine fillets, dense hulls) joins a face it is not on, and the faces stop closing.
std::optional<TriangleMesh> convex_polyhedron_mesh(const ConvexPolyhedron& poly);

}  // namespace csgray
