// The .FCStd reader's working state, shared by its parts: fcstd_graph.cpp reads the object
// graph (roles, colours, visibility, cycles, containers), fcstd_show.cpp walks what FreeCAD shows
// (containers, bodies, links, other documents) and fcstd_reader.cpp builds the tree of each shown
// solid. Private to importers/freecad/.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "importers/freecad/fcstd_breps.h"
#include "importers/freecad/fcstd_reader.h"
#include "importers/freecad/part_primitives.h"

namespace csgray::freecad::reading {

// Container: App::Part (its Placement moves its Group). Group: App::DocumentObjectGroup (no
// placement; members show by their own Visibility). Link: App::Link / LinkElement (an instance
// of another object, maybe in another file, maybe an array). LinkGroup: App::LinkGroup (its
// ElementList under its Placement).
enum class Role { Primitive, Boolean, Container, Group, Body, Shape, Link, LinkGroup, Ignored };

// Roles that stand for a solid: what a boolean may take as input and what may show.
inline bool is_solid(Role r) { return r == Role::Primitive || r == Role::Boolean || r == Role::Body || r == Role::Shape; }

struct Node {
    Role role = Role::Ignored;
    NodeKind op = NodeKind::Union;     // Boolean
    std::vector<size_t> inputs;        // Boolean: operands in order (Difference: base first)
    size_t parent = SIZE_MAX;          // the container (or link array) holding it
    std::vector<size_t> children;      // what it holds, when it is its parent (in Group order)
    bool visible = true;               // its own Visibility (Document.xml, else GuiDocument.xml)
};

// How FreeCAD draws an object (its view provider in GuiDocument.xml).
struct Look {
    Color color{0.8f, 0.8f, 0.8f, 1.f};  // ShapeColor (FreeCAD's default grey), alpha 1 - Transparency/100
    std::vector<Color> faces;  // DiffuseColor, when it lists more than one colour: one per face
};

// The colour most faces have (the first of those on a tie): what stands for a face-coloured
// object where one colour must do (a .csg's color()).
Color dominant_color(const std::vector<Color>& faces);

struct Reader;

// Everything one `read_fcstd` call shares across the documents it opens through links: the tree,
// the leaf numbering, and each document read once (by canonical path).
struct Session {
    const FcstdReadOptions& options;
    Diagnostics* warnings;
    Tree& tree;
    LeafMaker maker{tree};
    std::map<std::string, std::unique_ptr<Archive>> archives;
    std::map<std::string, std::unique_ptr<Reader>> documents;
    // Link instances expanded so far, bounded like the tree's nodes: arrays of arrays multiply,
    // and instances of empty targets make no node that would stop them.
    uint64_t instances = 0;

    // The document at `path` (already canonical), opened and classified on first use.
    Status open(const std::string& path, const SourceLocation& asked_by, Reader*& out);
};

// One link followed on the way to the object being shown, for cycle messages.
struct LinkHop {
    const Reader* doc;
    size_t object;
};
struct Reader {
    Reader(Session& s, Archive& a) : session(s), archive(a), options(s.options), warnings(s.warnings), tree(s.tree), maker(s.maker) {}
    Session& session;
    Archive& archive;
    const FcstdReadOptions& options;
    Diagnostics* warnings;
    Tree& tree;
    LeafMaker& maker;
    FcDocument doc;
    std::vector<Node> nodes;
    std::map<size_t, uint32_t> mesh_of;  // object -> Tree::meshes index, tessellated once
    std::set<size_t> stored_shape_checked;  // primitives whose stored shape was compared once

    SourceLocation where(size_t i) const { return {archive.path(), 0, 0, doc.objects[i].display()}; }
    void warn(size_t i, std::string message) {
        if (warnings) warnings->push_back(Diagnostic::warning(where(i), std::move(message)));
    }

    std::map<std::string, Look> looks;         // per object, from GuiDocument.xml (fcstd_look.cpp)
    std::map<size_t, uint32_t> face_colored_mesh_of;  // object -> its stored shape with DiffuseColor
    std::map<std::string, bool> gui_visible;   // Visibility per object, from GuiDocument.xml
    std::map<std::string, size_t> skipped;     // types without geometry, how many of each

    // Document.xml parsed, GuiDocument.xml read, roles assigned, graph checked.
    Status load();
    void read_gui_document();
    Status classify();
    Status check_cycles() const;
    Status check_containers();
    void note_skipped() const;

    // fcstd_show.cpp: the document's shown solids as roots (each a union operand).
    Status show_document(std::vector<LinkHop>& path, std::vector<uint32_t>& roots);
    // Shows object `i` and what it holds, placed in `frame` (its parent's frame), whatever its
    // own Visibility (the caller checked it; a link shows its target even when hidden). `path`:
    // the links followed to get here, for cycles across files.
    Status show(size_t i, const Affine& frame, std::vector<LinkHop>& path, std::vector<uint32_t>& roots);
    Status show_link(size_t i, const Affine& frame, std::vector<LinkHop>& path, std::vector<uint32_t>& roots);
    // LinkedObject: its document, the object it names, the object shown (inside it when the link
    // has a sub-name) and the placements of the objects between those two.
    Status resolve_link(size_t i, Reader*& target_doc, size_t& linked, size_t& target, Affine& sub_frame);
    Status show_solid(size_t i, const Affine& frame, std::vector<uint32_t>& roots);
    // fcstd_look.cpp: the object's look (the default one when GuiDocument.xml has none), and one
    // view provider's colours read into `looks`.
    Look look_of(size_t i) const;
    void read_look(pugi::xml_node view_provider);
    // An object with per-face colours is drawn from its stored shape, each triangle in the colour
    // of its face; `done` false: it has none that fits (the caller builds it as usual).
    Status face_colored_leaf(size_t i, const Affine& frame, const Look& look, uint32_t& node, bool& done);

    Status build(size_t root, const Affine& frame, uint32_t& node);
    Status shape_leaf(size_t i, const Affine& frame, uint32_t& node);
    // Object i's stored shape tessellated, read once for every leaf drawn from it: shape_leaf
    // and face_colored_leaf both need it, and a face-coloured object whose colours do not fit
    // its faces falls back to the plain leaf. Checked against --max-triangles.
    struct Tessellation {
        TriangleMesh mesh;  // moved into tree.meshes[in_tree] by the plain leaf
        BrepInfo info;
        bool empty_brep = false;
        uint32_t in_tree = kNoIndex;
    };
    std::map<size_t, Tessellation> tessellations;
    Status tessellated(size_t i, Tessellation*& out);
    // The mesh as read, wherever it now lives.
    const TriangleMesh& tessellated_mesh(const Tessellation& t) const {
        return t.in_tree != kNoIndex ? tree.meshes[t.in_tree] : t.mesh;
    }
    // The warning for a tessellation with unmatched edges (shape_leaf and face_colored_leaf).
    void warn_if_open(size_t i, const BrepInfo& info);
    // The leaf that draws object i's stored mesh `shape`, placed by `frame`.
    uint32_t stored_mesh_leaf(size_t i, uint32_t shape, const Affine& frame);
    void check_stored_shape(size_t i, double parameter_volume);

    // Stored BReps through the worker pool (fcstd_breps.cpp).
    StoredShapes stored_shapes;
    void read_shapes_ahead();
    Status stored_brep(size_t i, bool tessellate, TriangleMesh& mesh, BrepInfo& info, bool& empty_brep);
    Status stored_brep_bytes(size_t i, std::string& brep, bool& binary);
    BrepTolerance tolerance_of(size_t i);
    BrepClock::time_point brep_file_deadline();
};

}  // namespace csgray::freecad::reading
