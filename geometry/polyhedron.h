// Turning polygon faces (a polyhedron()'s, or OpenSCAD's own facets) into one of csgray's two
// exact shapes: a convex polyhedron (half-spaces) when the solid is convex, otherwise an outward
// triangle mesh. It lives in geometry/ rather than in the .csg importer because the faceted
// fidelity and the ground truth must turn the same facets into the same half-spaces, bit for
// bit, and neither should have to print and re-parse OpenSCAD text to get there.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/tree.h"

namespace csgray::geometry {

struct PolyhedronFaces {
    std::vector<uint32_t> indices;  // all faces' point indices, concatenated
    std::vector<uint32_t> starts;   // face f is indices[starts[f] .. starts[f+1]); size faces + 1
};

struct PolyhedronShape {
    enum class Kind { Empty, Convex, Mesh };
    Kind kind = Kind::Empty;
    ConvexPolyhedron convex;            // Kind::Convex
    TriangleMesh mesh;                  // Kind::Mesh
    std::vector<std::string> warnings;  // without location; the caller knows the statement
};

// How the undirected edges of a triangle surface are used. A closed, consistently oriented
// surface uses every one exactly twice, once in each direction.
struct EdgeReport {
    size_t boundary = 0, nonmanifold = 0, misoriented = 0;
    bool closed() const { return boundary == 0 && nonmanifold == 0; }
};
EdgeReport check_edges(const std::vector<std::array<uint32_t, 3>>& triangles);

// `points` are finite and every index is in range (the caller reports those with locations).
// Either winding convention is accepted: the orientation comes from the sign of the volume.
PolyhedronShape make_polyhedron(const std::vector<Vec3>& points, const PolyhedronFaces& faces);

}  // namespace csgray::geometry
