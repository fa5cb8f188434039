// The CGAL types the CGAL translation units of ground_truth/ share (exact_mesh.cpp,
// nef_fallback.cpp). Include it from those only: everything else sees ExactMesh, plain C++.
#pragma once
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>

namespace csgray::ground_truth::cgal {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using FaceIndex = Mesh::Face_index;
using VertexIndex = Mesh::Vertex_index;
using LeafMap = Mesh::Property_map<FaceIndex, int32_t>;

// Per face: the Primitive::input_index of the leaf the face lies on.
constexpr const char* kLeafProperty = "f:csgray_leaf";

inline LeafMap leaf_map(const Mesh& mesh) { return mesh.property_map<FaceIndex, int32_t>(kLeafProperty).first; }

}  // namespace csgray::ground_truth::cgal
