// The .FCStd object graph: each object's role, Visibility and colours (GuiDocument.xml), the
// types skipped for want of geometry, cycle and container checks.
#include <algorithm>
#include <set>

#include "importers/freecad/fcstd_reader_state.h"

namespace csgray::freecad::reading {

namespace {

// Structure without geometry of its own, never worth a mention: the origin and its axes and planes.
const std::set<std::string>& structural_types() {
    static const std::set<std::string> t = {"App::Origin", "App::Line", "App::Plane", "App::Point"};
    return t;
}

// Types whose stored shape is never a solid (sketches, datums): skipped, never tessellated.
const std::set<std::string>& no_solid_types() {
    static const std::set<std::string> t = {
        "Sketcher::SketchObject", "Sketcher::SketchObjectPython", "PartDesign::Plane", "PartDesign::Line",
        "PartDesign::Point", "PartDesign::CoordinateSystem", "PartDesign::ShapeBinder", "PartDesign::SubShapeBinder",
        "Part::Datum", "Part::DatumPlane", "Part::DatumLine", "Part::DatumPoint"};
    return t;
}

bool is_link_type(const std::string& t) {
    return t == "App::Link" || t == "App::LinkPython" || t == "App::LinkElement" || t == "App::LinkElementPython";
}

}  // namespace

Status Reader::classify() {
    nodes.resize(doc.objects.size());
    for (size_t i = 0; i < doc.objects.size(); ++i) {
        const FcObject& o = doc.objects[i];
        Node& n = nodes[i];
        // FreeCAD 0.19 and later keep Visibility in Document.xml; older documents only in the
        // view provider (GuiDocument.xml). Neither: FreeCAD shows the object.
        if (o.has("Visibility")) n.visible = read_bool_or(o, "Visibility", true);
        else if (auto g = gui_visible.find(o.name); g != gui_visible.end()) n.visible = g->second;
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
        } else if (is_link_type(t)) {
            n.role = Role::Link;
        } else if (t == "App::LinkGroup" || t == "App::LinkGroupPython") {
            n.role = Role::LinkGroup;
        } else if (no_solid_types().count(t)) {
            n.role = Role::Ignored;
            ++skipped[t];
        } else if (shape_file(o).empty() && o.has("Base") && o.has("Count") && o.has("PlacementList")) {
            // Draft's link arrays (ortho, polar, path arrays with use_link): a link extension
            // whose LinkedObject is Base and ElementCount Count, with no stored shape.
            n.role = Role::Link;
        } else if (o.property_type("Shape") == "Part::PropertyPartShape" && !shape_file(o).empty()) {
            // Any other type that stores a shape (PartDesign features, Draft arrays and clones,
            // Part::Mirroring, Compound, Refine, Python features, imported STEP): its shape.
            n.role = Role::Shape;
        } else {
            // Drawings, analyses, CAM jobs, spreadsheets, property bags, sketches, datums, and
            // shapes stored empty: nothing to draw.
            n.role = Role::Ignored;
            if (!structural_types().count(t)) ++skipped[t];
        }
    }
    return Status::success();
}

void Reader::note_skipped() const {
    if (!warnings || skipped.empty()) return;
    size_t total = 0;
    std::string list;
    for (const auto& [type, count] : skipped) {
        total += count;
        list += (list.empty() ? "" : ", ") + type + (count > 1 ? " (" + std::to_string(count) + ")" : "");
    }
    warnings->push_back(Diagnostic::note({archive.path()}, "skipped " + std::to_string(total) +
                                                               " object(s) without geometry: " + list));
}

// GuiDocument.xml (written by the GUI only, never by freecadcmd) holds each view provider's
// colours (fcstd_look.cpp) and its Visibility (the only copy before FreeCAD 0.19). It is
// optional: a damaged one costs the colours and a warning, not the model.
void Reader::read_gui_document() {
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
            std::string name = p.attribute("name").value();
            if (name != "Visibility") continue;
            std::string v = p.child("Bool").attribute("value").value();
            if (v == "true" || v == "false") gui_visible[vp.attribute("name").value()] = v == "true";
        }
        read_look(vp);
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
        // A link array's elements (App::LinkElement) and a LinkGroup's members show through it.
        const char* holds = r == Role::Container || r == Role::Group || r == Role::Body ? "Group"
                            : r == Role::Link || r == Role::LinkGroup                 ? "ElementList"
                                                                                       : nullptr;
        if (!holds) continue;
        for (const std::string& child : read_links(doc.objects[i], holds)) {
            size_t c = doc.index.at(child);
            if (nodes[c].parent != SIZE_MAX || c == i) continue;  // FreeCAD allows one parent
            nodes[c].parent = i;
            nodes[i].children.push_back(c);
        }
    }
    // Parent chains must end: walk up to the first resolved ancestor, memoised so that a
    // million nested containers cost a million steps. An object met again on its path is a cycle.
    enum : char { kNew, kOnPath, kDone };
    std::vector<char> state(nodes.size(), kNew);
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
        for (size_t o : path) state[o] = kDone;
    }
    return Status::success();
}

}  // namespace csgray::freecad::reading
