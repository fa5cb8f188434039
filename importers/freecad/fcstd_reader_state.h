// The .FCStd reader's working state, shared by its two halves: fcstd_graph.cpp reads the object
// graph (roles, colours, cycles, containers, what is shown) and fcstd_reader.cpp builds the
// tree from it. Private to importers/freecad/.
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "importers/freecad/fcstd_breps.h"
#include "importers/freecad/fcstd_reader.h"
#include "importers/freecad/part_primitives.h"

namespace csgray::freecad::reading {

enum class Role { Primitive, Boolean, Container, Group, Body, Shape, Ignored };

// Properties through which a feature uses (and FreeCAD's GUI hides) other objects.
const std::vector<std::string>& consuming_properties();

// Roles that stand for a solid: what a boolean may take as input and what may show.
inline bool is_solid(Role r) { return r == Role::Primitive || r == Role::Boolean || r == Role::Body || r == Role::Shape; }

struct Node {
    Role role = Role::Ignored;
    NodeKind op = NodeKind::Union;     // Boolean
    std::vector<size_t> inputs;        // Boolean: operands in order (Difference: base first)
    size_t parent = SIZE_MAX;          // the container holding it
    bool visible = true;               // its own Visibility property
};

struct Reader {
    Archive& archive;
    const FcstdReadOptions& options;
    Diagnostics* warnings;
    Tree& tree;
    FcDocument doc;
    std::vector<Node> nodes;
    LeafMaker maker{tree};
    std::map<size_t, uint32_t> mesh_of;  // object -> Tree::meshes index, tessellated once
    std::set<size_t> stored_shape_checked;  // primitives whose stored shape was compared once

    SourceLocation where(size_t i) const { return {archive.path(), 0, 0, doc.objects[i].display()}; }
    void warn(size_t i, std::string message) {
        if (warnings) warnings->push_back(Diagnostic::warning(where(i), std::move(message)));
    }

    std::map<std::string, Color> colors;  // ShapeColor per object, from GuiDocument.xml
    std::vector<char> chain_visible;      // every container above the object is visible
    std::vector<Affine> chain_frame;      // the App::Part placements above it, outermost first

    void read_colors();
    Status classify();
    Status check_cycles() const;
    Status check_containers();
    bool shown(size_t i, const std::vector<std::vector<size_t>>& consumers) const;
    bool visible_in_containers(size_t i) const;
    Status build(size_t root, const Affine& frame, uint32_t& node);
    Status shape_leaf(size_t i, const Affine& frame, uint32_t& node);
    void check_stored_shape(size_t i, double parameter_volume);

    // Stored BReps through the worker pool (fcstd_breps.cpp).
    StoredShapes stored_shapes;
    void read_shapes_ahead(const std::vector<std::vector<size_t>>& consumers);
    Status stored_brep(size_t i, bool tessellate, TriangleMesh& mesh, BrepInfo& info, bool& empty_brep);
    Status stored_brep_bytes(size_t i, std::string& brep, bool& binary);
    BrepTolerance tolerance_of(size_t i);
    BrepClock::time_point brep_file_deadline();
};

}  // namespace csgray::freecad::reading
