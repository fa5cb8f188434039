// The FreeCAD objects a csgray::Tree becomes, decided before anything is written: one Part
// primitive per leaf whose transform a Placement plus the primitive's own dimensions can hold,
// a Part::Feature with a stored BRep shape for every other leaf, and Part booleans for the
// operations. No XML, zip or OCCT here, so the decisions are testable on their own.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"
#include "exporters/freecad/placement.h"

namespace csgray::exporters::freecad {

struct FloatProperty {
    std::string name;  // "Length", "Radius1", ...
    std::string type;  // "App::PropertyLength": FreeCAD restores a property only when it matches
    double value = 0;
};

struct FcObject {
    std::string type;   // "Part::Box", "Part::Cut", "Part::Feature", ...
    std::string name;   // unique in the document, FreeCAD's identifier rules
    std::string label;  // what the tree view shows
    std::string label2; // FreeCAD's description: the csgray provenance (file:line:col)
    std::vector<FloatProperty> floats;
    Placement placement;
    std::string base, tool;           // Part::Cut
    std::vector<std::string> shapes;  // Part::MultiFuse / Part::MultiCommon
    uint32_t brep_primitive = kNoIndex;  // Part::Feature: the primitive whose world shape is stored
    std::string shape_file;              // Part::Feature: "PartShapeN.brp" in the archive
    bool has_color = false;
    Color color;                // a boolean: its base's (first operand's) colour, when that has one
    std::string diffuse_file;   // has_color: "DiffuseColorN", the view provider's DiffuseColor data
    bool visible = true;  // FreeCAD hides the operands of a boolean; only the top shows
    std::vector<std::string> dependencies;  // the objects this one links to
};

struct FcPlan {
    std::vector<FcObject> objects;  // dependencies first, as FreeCAD lists them
    uint32_t brep_features = 0;     // leaves stored as Part::Feature shapes
};

// Leaves (iterative post-order walk, so a million-deep tree is no problem):
//  - Box: Part::Box when the affine is a rotation times an axis scale (mirrors included: the
//    box moves, it does not turn inside out); a sheared box becomes a Part::Feature.
//  - Sphere: always Part::Sphere (uniform scale) or Part::Ellipsoid (any other invertible map:
//    the image of a ball under A is the ellipsoid of A A^T's eigenvectors, Radius1 along z).
//  - Cone: Part::Cylinder / Part::Cone when the cross-section stays circular; a mirror along the
//    axis swaps the radii. Otherwise a Part::Feature.
//  - Torus: Part::Torus under a similarity; otherwise a Part::Feature.
//  - Convex polyhedra and meshes: always a Part::Feature.
// Operations: union -> Part::MultiFuse, intersection -> Part::MultiCommon, difference ->
// Part::Cut with the rest fused into one tool; an operation of one child is that child (FreeCAD's
// multi-booleans refuse fewer than two shapes).
// Names: the leaf's provenance object name (Primitive::where.object; "Name (Label)" as the
// FreeCAD importer writes it gives both back) when it has one, made a valid unique identifier;
// otherwise FreeCAD's own defaults ("Box", "Box001", "Cut", "Fusion"...). Operations have no
// provenance in the tree, so they always get the defaults.
Status plan_document(const Tree& tree, FcPlan& plan);

}  // namespace csgray::exporters::freecad
