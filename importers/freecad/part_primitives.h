// FreeCAD's Part primitives (Part/App/PrimitiveFeature.cpp, FeaturePartBox.cpp, 0.20) as exact
// csgray leaves: Box, Cylinder, Cone, Sphere, Ellipsoid, Torus, Wedge, Prism. Angular sectors
// (Angle < 360, Angle1/Angle2 latitudes) become intersections with half-space polyhedra.
#pragma once
#include <cstdint>
#include <string>

#include "core/status.h"
#include "core/tree.h"
#include "importers/freecad/fcstd_document.h"

namespace csgray::freecad {

struct LeafMaker {
    Tree& tree;
    uint32_t next_input_index = 0;

    uint32_t leaf(Primitive p) {
        p.input_index = next_input_index++;
        return tree.add_leaf(std::move(p));
    }
};

struct PrimitiveResult {
    bool mapped = false;       // false: no exact form for these parameters; use the stored shape
    std::string why_unmapped;  // for the caller's warning
    uint32_t node = kNoIndex;
    double volume = 0;         // the solid's volume from the parameters (for the stale-shape check)
};

bool is_part_primitive(const std::string& type);

// `to_world` = containers' placements * the object's own Placement.
Status build_primitive(const FcObject& o, const Affine& to_world, const SourceLocation& where, LeafMaker& maker,
                       PrimitiveResult& out);

// The polyhedron bounded by `planes` (unit outward normals), its vertices found by intersecting
// every three planes; the solid must be bounded.
ConvexPolyhedron convex_from_planes(std::vector<Plane> planes);

}  // namespace csgray::freecad
