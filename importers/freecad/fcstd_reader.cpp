#include "importers/freecad/fcstd_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "importers/freecad/part_primitives.h"

namespace csgray::freecad {

namespace {

enum class Role { Primitive, Boolean, Container, Group, Body, Shape, Ignored };

// Types that carry no solid of their own: datums, sketches (wires), spreadsheets, notes.
const std::set<std::string>& ignored_types() {
    static const std::set<std::string> t = {
        "App::Origin", "App::Line", "App::Plane", "App::Point", "App::TextDocument", "App::Annotation",
        "App::AnnotationLabel", "App::VarSet", "App::MaterialObjectPython", "App::FeatureTest",
        "Sketcher::SketchObject", "Sketcher::SketchObjectPython", "Spreadsheet::Sheet",
        "PartDesign::Plane", "PartDesign::Line", "PartDesign::Point", "PartDesign::CoordinateSystem"};
    return t;
}

// Properties through which a feature uses (and FreeCAD's GUI hides) other objects.
const std::vector<std::string>& consuming_properties() {
    static const std::vector<std::string> p = {"Base", "Tool", "Shapes", "Source", "Sections", "Links",
                                               "Objects", "Spine", "Profile", "BaseFeature"};
    return p;
}

bool is_binary_shape(const std::string& file) {
    return file.size() > 4 && file.compare(file.size() - 4, 4, ".bin") == 0;
}

// Roles that stand for a solid: what a boolean may take as input and what may show.
bool is_solid(Role r) { return r == Role::Primitive || r == Role::Boolean || r == Role::Body || r == Role::Shape; }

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
    std::vector<Status>* warnings;
    Tree& tree;
    FcDocument doc;
    std::vector<Node> nodes;
    LeafMaker maker{tree};
    std::map<size_t, uint32_t> mesh_of;  // object -> Tree::meshes index, tessellated once

    SourceLocation where(size_t i) const { return {archive.path(), 0, 0, doc.objects[i].display()}; }
    void warn(size_t i, std::string message) {
        if (warnings) warnings->push_back(Status::error(where(i), std::move(message)));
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
};

Status Reader::classify() {
    nodes.resize(doc.objects.size());
    for (size_t i = 0; i < doc.objects.size(); ++i) {
        const FcObject& o = doc.objects[i];
        Node& n = nodes[i];
        n.visible = read_bool_or(o, "Visibility", true);
        // Every link must name an object of this document (XLinks to other files excepted).
        // Every property is checked, whatever its declared type: the readers below follow
        // Link elements by property name, and a damaged file may declare any type (found by
        // fuzz/, regression in tests/robustness/fuzz_cases/).
        for (const auto& [prop, xml] : o.properties) {
            for (const std::string& target : read_links(o, prop))
                if (!doc.find(target))
                    return Status::error(where(i), "property '" + prop + "' links to missing object '" + target + "'");
        }
        const std::string& t = o.type;
        auto inputs = [&](std::initializer_list<const char*> props) {
            for (const char* p : props)
                for (const std::string& target : read_links(o, p)) n.inputs.push_back(doc.index.at(target));
        };
        if (is_part_primitive(t)) {
            n.role = Role::Primitive;
        } else if (t == "Part::Cut" || t == "Part::Fuse" || t == "Part::Common") {
            n.role = Role::Boolean;
            n.op = t == "Part::Cut" ? NodeKind::Difference : t == "Part::Fuse" ? NodeKind::Union : NodeKind::Intersection;
            if (read_links(o, "Base").empty()) return Status::error(where(i), t + " has no Base");
            if (read_links(o, "Tool").empty()) return Status::error(where(i), t + " has no Tool");
            inputs({"Base", "Tool"});
        } else if (t == "Part::MultiFuse" || t == "Part::MultiCommon") {
            n.role = Role::Boolean;
            n.op = t == "Part::MultiFuse" ? NodeKind::Union : NodeKind::Intersection;
            inputs({"Shapes"});
            if (n.inputs.empty()) return Status::error(where(i), t + " has no Shapes");
        } else if (t == "App::Part") {
            n.role = Role::Container;
        } else if (t == "App::DocumentObjectGroup" || t == "App::DocumentObjectGroupPython") {
            n.role = Role::Group;
        } else if (t == "PartDesign::Body") {
            n.role = Role::Body;
        } else if (ignored_types().count(t)) {
            n.role = Role::Ignored;
        } else if (o.property_type("Shape") == "Part::PropertyPartShape") {
            n.role = Role::Shape;
        } else {
            return Status::error(where(i), "unknown object type '" + t + "' (no Part shape to fall back on)");
        }
    }
    return Status::success();
}

// GuiDocument.xml (written by the GUI only, never by freecadcmd) holds each view provider's
// ShapeColor, packed as r << 24 | g << 16 | b << 8 | transparency. It is optional: a damaged
// one costs the colours and a warning, not the model.
void Reader::read_colors() {
    if (!archive.has("GuiDocument.xml")) return;
    std::string text;
    pugi::xml_document gui;
    Status st = archive.read("GuiDocument.xml", text);
    // pugixml, as for Document.xml; only fixed paths are read, so its depth does not matter.
    if (st.ok && !gui.load_buffer(text.data(), text.size()))
        st = Status::error({archive.path()}, "GuiDocument.xml is malformed XML");
    if (!st.ok) {
        if (warnings) warnings->push_back(Status::error(st.where, st.message + "; colours ignored"));
        return;
    }
    for (pugi::xml_node vp : gui.child("Document").child("ViewProviderData").children("ViewProvider")) {
        for (pugi::xml_node p : vp.child("Properties").children("Property")) {
            if (std::string(p.attribute("name").value()) != "ShapeColor") continue;
            pugi::xml_attribute v = p.child("PropertyColor").attribute("value");
            if (!v) continue;
            uint32_t packed = v.as_uint();
            Color c;
            c.r = float((packed >> 24) & 0xff) / 255.f;
            c.g = float((packed >> 16) & 0xff) / 255.f;
            c.b = float((packed >> 8) & 0xff) / 255.f;
            colors[vp.attribute("name").value()] = c;
        }
    }
}

// Boolean inputs must form a DAG, whatever is visible: a depth-first walk with an explicit
// stack, colouring objects on the current path.
Status Reader::check_cycles() const {
    enum : char { kNew, kOnPath, kDone };
    std::vector<char> color(nodes.size(), kNew);
    for (size_t start = 0; start < nodes.size(); ++start) {
        if (color[start] != kNew) continue;
        std::vector<std::pair<size_t, size_t>> stack{{start, 0}};  // object, next input
        color[start] = kOnPath;
        while (!stack.empty()) {
            auto& [i, next] = stack.back();
            if (next == nodes[i].inputs.size()) {
                color[i] = kDone;
                stack.pop_back();
                continue;
            }
            size_t c = nodes[i].inputs[next++];
            if (color[c] == kOnPath) {
                std::string chain;
                bool on = false;
                for (const auto& frame : stack) {
                    on |= frame.first == c;
                    if (on) chain += doc.objects[frame.first].display() + " -> ";
                }
                return Status::error(where(c), "cyclic link: " + chain + doc.objects[c].display());
            }
            if (color[c] == kNew) {
                color[c] = kOnPath;
                stack.push_back({c, 0});
            }
        }
    }
    return Status::success();
}

Status Reader::check_containers() {
    for (size_t i = 0; i < doc.objects.size(); ++i) {
        Role r = nodes[i].role;
        if (r != Role::Container && r != Role::Group && r != Role::Body) continue;
        for (const std::string& child : read_links(doc.objects[i], "Group")) {
            size_t c = doc.index.at(child);
            if (nodes[c].parent == SIZE_MAX) nodes[c].parent = i;
        }
    }
    // Each object's visibility and frame through its containers, memoised so that a chain of a
    // million nested containers costs a million steps: walk up to the first resolved ancestor,
    // then resolve the path downwards. An object met again on its own path is a cycle.
    enum : char { kNew, kOnPath, kDone };
    std::vector<char> state(nodes.size(), kNew);
    chain_visible.assign(nodes.size(), 1);
    chain_frame.assign(nodes.size(), Affine{});
    std::vector<size_t> path;
    for (size_t i = 0; i < nodes.size(); ++i) {
        path.clear();
        size_t at = i;
        while (at != SIZE_MAX && state[at] == kNew) {
            state[at] = kOnPath;
            path.push_back(at);
            at = nodes[at].parent;
        }
        if (at != SIZE_MAX && state[at] == kOnPath) {
            std::string chain;
            auto from = std::find(path.begin(), path.end(), at);
            for (auto it = from; it != path.end(); ++it) chain += doc.objects[*it].display() + " -> ";
            return Status::error(where(at), "cyclic container Group: " + chain + doc.objects[at].display());
        }
        for (auto it = path.rbegin(); it != path.rend(); ++it) {
            size_t o = *it, p = nodes[o].parent;
            bool parent_visible = true;
            Affine parent_frame;
            if (p != SIZE_MAX) {
                parent_visible = chain_visible[p] && nodes[p].visible;
                parent_frame = chain_frame[p];
                // Groups have no placement and bodies bake theirs into their shape.
                if (nodes[p].role == Role::Container) {
                    Affine a;
                    Status st = read_placement(doc.objects[p], where(p), a);
                    if (!st.ok) return st;
                    parent_frame = parent_frame * a;
                }
            }
            chain_visible[o] = parent_visible;
            chain_frame[o] = parent_frame;
            state[o] = kDone;
        }
    }
    return Status::success();
}

bool Reader::visible_in_containers(size_t i) const { return nodes[i].visible && chain_visible[i]; }

bool Reader::shown(size_t i, const std::vector<std::vector<size_t>>& consumers) const {
    if (!is_solid(nodes[i].role)) return false;
    // A body shows its tip through its own shape; its features never show by themselves.
    if (nodes[i].parent != SIZE_MAX && nodes[nodes[i].parent].role == Role::Body) return false;
    if (!visible_in_containers(i)) return false;
    for (size_t c : consumers[i])
        if (visible_in_containers(c)) return false;
    return true;
}

void Reader::check_stored_shape(size_t i, double parameter_volume) {
    std::string file = shape_file(doc.objects[i]);
    if (file.empty() || !archive.has(file)) return;
    std::string brep;
    if (!archive.read(file, brep).ok || brep.empty()) return;
    TriangleMesh none;
    BrepInfo info;
    BrepMeshOptions measure = options.mesh;
    measure.tessellate = false;
    if (!brep_to_mesh(brep, where(i), measure, none, info, is_binary_shape(file)).ok || !info.has_solid) return;
    // FreeCAD's ellipsoid is a sphere under a non-uniform GTransform, which OCCT approximates by
    // B-splines whose volume is off by up to about 1% (sectors worst); other shapes are exact.
    double tolerance = doc.objects[i].type == "Part::Ellipsoid" ? 2e-2 : 1e-4;
    if (std::fabs(info.volume - parameter_volume) > tolerance * std::fmax(parameter_volume, info.volume))
        warn(i, "stored shape (volume " + std::to_string(info.volume) + ") disagrees with the parameters (volume " +
                    std::to_string(parameter_volume) + "); using the parameters, as a FreeCAD recompute would");
}

Status Reader::shape_leaf(size_t i, const Affine& frame, uint32_t& node) {
    node = kNoIndex;
    auto cached = mesh_of.find(i);
    uint32_t shape = kNoIndex;
    if (cached != mesh_of.end()) {
        shape = cached->second;
    } else {
        std::string file = shape_file(doc.objects[i]);
        if (file.empty()) return Status::error(where(i), "has no stored shape (Shape property without a file)");
        if (!safe_entry_name(file))
            return Status::error(where(i), "refusing archive entry name '" + file + "' (absolute or '..' path)");
        if (!archive.has(file)) return Status::error(where(i), "stored shape '" + file + "' is missing from the archive");
        std::string brep;
        Status st = archive.read(file, brep);
        if (!st.ok) return st;
        TriangleMesh mesh;
        BrepInfo info;
        st = brep_to_mesh(brep, where(i), options.mesh, mesh, info, is_binary_shape(file));
        if (!st.ok) return st;
        if (!info.has_solid || mesh.triangles.empty()) {
            if (!brep.empty() && nodes[i].role != Role::Body) warn(i, "stored shape has no solid; nothing to show");
            mesh_of[i] = kNoIndex;
            return Status::success();
        }
        if (info.open_edges)
            warn(i, "tessellated shape is not closed (" + std::to_string(info.open_edges) +
                        " unmatched edges); its inside may be wrong near them");
        shape = uint32_t(tree.meshes.size());
        tree.meshes.push_back(std::move(mesh));
        mesh_of[i] = shape;
    }
    if (shape == kNoIndex) return Status::success();
    Primitive p;
    p.kind = PrimitiveKind::Mesh;
    p.shape = shape;
    p.transform = frame;  // the stored shape already includes the object's own Placement
    p.where = where(i);
    node = maker.leaf(p);
    return Status::success();
}

// Post-order over the object graph with an explicit stack: shared inputs are expanded once
// per use (the tree has no sharing). check_cycles() has already ruled out cyclic inputs.
Status Reader::build(size_t root, const Affine& root_frame, uint32_t& result) {
    struct Frame {
        size_t object;
        Affine frame;  // where the object's Placement / stored shape lives
        size_t next = 0;
        Affine inputs_frame;  // Boolean: frame * its own Placement, read at its first input
        std::vector<uint32_t> children;
        bool base_missing = false;
    };
    std::vector<Frame> stack;
    stack.push_back({root, root_frame});
    result = kNoIndex;
    auto finish = [&](uint32_t node) {
        stack.pop_back();
        if (stack.empty()) {
            result = node;
            return;
        }
        Frame& parent = stack.back();
        if (node == kNoIndex && parent.children.empty() && nodes[parent.object].op == NodeKind::Difference)
            parent.base_missing = true;
        if (node != kNoIndex) parent.children.push_back(node);
    };
    while (!stack.empty()) {
        if (tree.primitives.size() > options.max_primitives)
            return Status::error(where(root), "expands to more than " + std::to_string(options.max_primitives) +
                                                  " primitives (inputs shared by many booleans)");
        Frame& f = stack.back();
        size_t i = f.object;
        const Node& n = nodes[i];
        if (n.role == Role::Primitive) {
            Affine placement;
            Status st = read_placement(doc.objects[i], where(i), placement);
            if (!st.ok) return st;
            PrimitiveResult r;
            st = build_primitive(doc.objects[i], f.frame * placement, where(i), maker, r);
            if (!st.ok) return st;
            uint32_t node = r.node;
            if (r.mapped) {
                check_stored_shape(i, r.volume);
            } else {
                warn(i, "no exact form for " + r.why_unmapped + "; using its stored shape as a mesh");
                st = shape_leaf(i, f.frame, node);
                if (!st.ok) return st;
            }
            finish(node);
        } else if (n.role == Role::Shape || n.role == Role::Body) {
            uint32_t node;
            Status st = shape_leaf(i, f.frame, node);
            if (!st.ok) return st;
            finish(node);
        } else if (n.role == Role::Boolean) {
            if (f.next < n.inputs.size()) {
                size_t c = n.inputs[f.next++];
                if (!is_solid(nodes[c].role))
                    return Status::error(where(i), "input '" + doc.objects[c].display() + "' (" + doc.objects[c].type +
                                                       ") is not a solid");
                if (f.next == 1) {
                    Affine placement;
                    Status st = read_placement(doc.objects[i], where(i), placement);
                    if (!st.ok) return st;
                    // A boolean's result is moved by its own Placement, on top of its inputs'.
                    f.inputs_frame = f.frame * placement;
                }
                Affine child_frame = f.inputs_frame;  // f dangles once the stack grows
                stack.push_back({c, child_frame});
                continue;
            }
            uint32_t node = kNoIndex;
            if (!f.children.empty() && !f.base_missing) {
                if (n.op == NodeKind::Intersection && f.children.size() < n.inputs.size()) node = kNoIndex;  // an empty operand
                else node = f.children.size() == 1 ? f.children[0] : tree.add_operation(n.op, f.children);
            }
            finish(node);
        } else {
            return Status::error(where(i), "is not a solid (" + doc.objects[i].type + ")");
        }
    }
    return Status::success();
}

}  // namespace

Status read_fcstd(Archive& archive, Tree& out, std::vector<Status>* warnings, const FcstdReadOptions& options) {
    out = Tree{};
    if (!archive.has("Document.xml"))
        return Status::error({archive.path()}, "archive has no Document.xml: not a FreeCAD document");
    std::string xml;
    Status st = archive.read("Document.xml", xml);
    if (!st.ok) return st;
    Reader r{archive, options, warnings, out, {}, {}};
    st = parse_document(xml, archive.path(), options.document, r.doc);
    if (!st.ok) return st;
    st = r.classify();
    if (!st.ok) return st;
    r.read_colors();
    st = r.check_cycles();
    if (!st.ok) return st;
    st = r.check_containers();
    if (!st.ok) return st;

    std::vector<std::vector<size_t>> consumers(r.doc.objects.size());
    for (size_t i = 0; i < r.doc.objects.size(); ++i) {
        if (r.nodes[i].role == Role::Ignored) continue;
        for (const std::string& prop : consuming_properties())
            for (const std::string& target : read_links(r.doc.objects[i], prop))
                consumers[r.doc.index.at(target)].push_back(i);
    }
    std::vector<uint32_t> roots;
    for (size_t i = 0; i < r.doc.objects.size(); ++i) {
        if (!r.shown(i, consumers)) continue;
        uint32_t node;
        size_t first_leaf = out.primitives.size();
        st = r.build(i, r.chain_frame[i], node);
        if (!st.ok) return st;
        if (node != kNoIndex) roots.push_back(node);
        // FreeCAD draws a shown object in its own colour, whatever its inputs' colours were.
        auto color = r.colors.find(r.doc.objects[i].name);
        if (color != r.colors.end())
            for (size_t p = first_leaf; p < out.primitives.size(); ++p) {
                out.primitives[p].color = color->second;
                out.primitives[p].has_color = true;
            }
    }
    if (roots.size() == 1) out.root = roots[0];
    else if (roots.size() > 1) out.root = out.add_operation(NodeKind::Union, roots);
    return Status::success();
}

Status read_fcstd_file(const std::string& path, Tree& out, std::vector<Status>* warnings,
                       const FcstdReadOptions& options) {
    std::unique_ptr<Archive> archive;
    Status st = Archive::open(path, options.archive, archive);
    if (!st.ok) return st;
    return read_fcstd(*archive, out, warnings, options);
}

}  // namespace csgray::freecad
