// The .FCStd object graph: each object's role, colours from GuiDocument.xml, cycle and container
// checks, and which objects FreeCAD shows (the roots the tree is built from).
#include <algorithm>
#include <set>

#include "importers/freecad/fcstd_reader_state.h"

namespace csgray::freecad::reading {

namespace {

// Types that carry no solid of their own: datums, sketches (wires), spreadsheets, notes.
const std::set<std::string>& ignored_types() {
    static const std::set<std::string> t = {
        "App::Origin", "App::Line", "App::Plane", "App::Point", "App::TextDocument", "App::Annotation",
        "App::AnnotationLabel", "App::VarSet", "App::MaterialObjectPython", "App::FeatureTest",
        "Sketcher::SketchObject", "Sketcher::SketchObjectPython", "Spreadsheet::Sheet",
        "PartDesign::Plane", "PartDesign::Line", "PartDesign::Point", "PartDesign::CoordinateSystem"};
    return t;
}

}  // namespace

const std::vector<std::string>& consuming_properties() {
    static const std::vector<std::string> p = {"Base", "Tool", "Shapes", "Source", "Sections", "Links",
                                               "Objects", "Spine", "Profile", "BaseFeature"};
    return p;
}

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
        if (warnings) warnings->push_back(Diagnostic::warning(st.where, st.message + "; colours ignored"));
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

}  // namespace csgray::freecad::reading
