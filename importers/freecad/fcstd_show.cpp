// What FreeCAD shows, walked from the top of a document: every object whose own Visibility is
// true, inside containers that are shown (App::Part and App::LinkGroup move what they hold by
// their Placement; a DocumentObjectGroup is only a folder), PartDesign bodies through their
// visible features, and App::Link instances of objects of this or another document. Only the
// stored Visibility matters: a boolean's operands are hidden when FreeCAD's GUI makes the
// boolean, and an operand the user shows again is drawn (the source of a Part::Mirroring).
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/byte_io.h"
#include "core/limits.h"
#include "importers/freecad/fcstd_reader_state.h"

namespace csgray::freecad::reading {

namespace {

// Links followed one inside another; FreeCAD's own assemblies nest a handful deep.
constexpr size_t kMaxLinkDepth = 64;

std::string path_name(const std::vector<LinkHop>& path, size_t from) {
    std::string chain;
    for (size_t k = from; k < path.size(); ++k) {
        const Reader& r = *path[k].doc;
        chain += (chain.empty() ? "" : " -> ") + r.archive.path() + ": " + r.doc.objects[path[k].object].display();
    }
    return chain;
}

// FreeCAD's PropertyPlacementList / PropertyVectorList data files: a uint32 count, then per item
// 7 doubles (position, quaternion Q0..Q3) or 3 doubles (x, y, z), little-endian.
Status read_list_file(Archive& archive, const FcObject& o, const std::string& prop, const char* tag, size_t doubles,
                      const SourceLocation& where, std::vector<std::vector<double>>& out) {
    out.clear();
    auto it = o.properties.find(prop);
    if (it == o.properties.end()) return Status::success();
    std::string file = it->second.child(tag).attribute("file").value();
    if (file.empty() || !archive.has(file)) return Status::success();  // FreeCAD writes none when empty
    std::string bytes;
    Status st = archive.read(file, bytes);
    if (!st.ok) return st;
    ByteReader r(bytes);
    uint32_t count = 0;
    if (!r.get(count) || !r.fits(count, 8 * doubles))
        return Status::error(where, "property '" + prop + "' data '" + file + "' is shorter than its count");
    out.resize(count, std::vector<double>(doubles));
    for (auto& item : out)
        for (double& d : item)
            if (!r.get(d) || !std::isfinite(d)) return Status::error(where, "property '" + prop + "' holds a non-finite number");
    return Status::success();
}

// App::PropertyBoolList as FreeCAD writes it: boost::dynamic_bitset's string, the last
// element first ("1011": element 2 hidden).
std::vector<char> read_bool_list(const FcObject& o, const std::string& prop) {
    std::vector<char> out;
    auto it = o.properties.find(prop);
    if (it == o.properties.end()) return out;
    std::string v = it->second.child("BoolList").attribute("value").value();
    for (auto c = v.rbegin(); c != v.rend(); ++c) out.push_back(*c == '1');
    return out;
}

Affine placement_of(const std::vector<double>& v) { return placement_to_affine(v[0], v[1], v[2], v[3], v[4], v[5], v[6]); }

}  // namespace

Status Session::open(const std::string& path, const SourceLocation& asked_by, Reader*& out) {
    auto known = documents.find(path);
    if (known != documents.end()) {
        out = known->second.get();
        return Status::success();
    }
    std::unique_ptr<Archive> archive;
    Status st = Archive::open(path, options.limits, options.archive, archive);
    if (!st.ok) return Status::error(asked_by, "linked document: " + st.to_string());
    auto reader = std::make_unique<Reader>(*this, *archive);
    archives[path] = std::move(archive);
    out = reader.get();
    documents[path] = std::move(reader);
    return out->load();
}

Status Reader::show_document(std::vector<LinkHop>& path, std::vector<uint32_t>& roots) {
    for (size_t i = 0; i < doc.objects.size(); ++i) {
        if (nodes[i].parent != SIZE_MAX) continue;  // shown through its container
        // A folder is entered whatever its own Visibility: FreeCAD draws its members by theirs.
        if (!nodes[i].visible && nodes[i].role != Role::Group) continue;
        Status st = show(i, Affine{}, path, roots);
        if (!st.ok) return st;
    }
    return Status::success();
}

Status Reader::show_solid(size_t i, const Affine& frame, std::vector<uint32_t>& roots) {
    uint32_t node = kNoIndex;
    size_t first_leaf = tree.primitives.size();
    const Look look = look_of(i);
    bool per_face = false;
    Status st;
    // Faces coloured one by one are faces of the object's own shape: drawn from its stored
    // shape, whatever csgray could build from its parameters or inputs.
    if (!look.faces.empty() && !shape_file(doc.objects[i]).empty()) st = face_colored_leaf(i, frame, look, node, per_face);
    if (st.ok && !per_face) st = build(i, frame, node);
    if (!st.ok) return st;
    if (node != kNoIndex) roots.push_back(node);
    // FreeCAD draws a shown object in its own colour, whatever its inputs' colours were; one
    // without a look of its own in FreeCAD's default grey. Per-face colours win over it in the
    // picture (TriangleMesh::triangle_colors); the primitive keeps the dominant one for formats
    // with one colour per leaf.
    Color color = look.color;
    if (per_face) color = dominant_color(look.faces);
    for (size_t p = first_leaf; p < tree.primitives.size(); ++p) {
        tree.primitives[p].color = color;
        tree.primitives[p].has_color = true;
    }
    return Status::success();
}

// Containers are walked with an explicit stack (documents nest App::Parts a hundred thousand
// deep, tests/importers/freecad/deep_documents_test.cpp); only links recurse, bounded.
Status Reader::show(size_t start, const Affine& start_frame, std::vector<LinkHop>& path, std::vector<uint32_t>& roots) {
    std::vector<std::pair<size_t, Affine>> stack{{start, start_frame}};
    while (!stack.empty()) {
        auto [i, frame] = stack.back();
        stack.pop_back();
        const Node& n = nodes[i];
        const FcObject& o = doc.objects[i];
        auto push_children = [&](const Affine& inside) {
            // Reversed, so that the stack shows them in Group order.
            for (size_t k = n.children.size(); k-- > 0;) {
                size_t c = n.children[k];
                if (nodes[c].visible || nodes[c].role == Role::Group) stack.push_back({c, inside});
            }
        };
        Status st;
        switch (n.role) {
            case Role::Primitive:
            case Role::Boolean:
            case Role::Shape:
                st = show_solid(i, frame, roots);
                break;
            case Role::Body: {
                // FreeCAD draws a body's visible features (normally its Tip alone). The body's
                // own shape is its Tip's, placed by the body: it stands for the Tip; any other
                // visible feature is in the body's frame.
                std::vector<std::string> tip = read_links(o, "Tip");
                size_t t = tip.empty() ? SIZE_MAX : doc.index.at(tip[0]);
                if (t == SIZE_MAX || nodes[t].visible) st = show_solid(i, frame, roots);
                Affine placement;
                if (st.ok) st = read_placement(o, where(i), placement);
                for (size_t c : n.children) {
                    if (!st.ok) break;
                    if (c != t && is_solid(nodes[c].role) && nodes[c].visible) st = show_solid(c, frame * placement, roots);
                }
                break;
            }
            case Role::Container:
            case Role::LinkGroup: {
                Affine placement;
                st = read_placement(o, where(i), placement);
                if (!st.ok) break;
                if (n.role == Role::Container) {
                    push_children(frame * placement);
                    break;
                }
                // VisibilityList counts ElementList's entries, which may hold members that
                // belong to another container (shown there, not here).
                const std::vector<char> visibility = read_bool_list(o, "VisibilityList");
                const std::vector<std::string> members = read_links(o, "ElementList");
                for (size_t k = members.size(); k-- > 0;) {
                    size_t c = doc.index.at(members[k]);
                    bool visible = k < visibility.size() ? visibility[k] != 0 : nodes[c].visible;
                    if (nodes[c].parent == i && (visible || nodes[c].role == Role::Group)) stack.push_back({c, frame * placement});
                }
                break;
            }
            case Role::Group:
                push_children(frame);
                break;
            case Role::Link:
                st = show_link(i, frame, path, roots);
                break;
            case Role::Ignored:
                break;
        }
        if (!st.ok) return st;
    }
    return Status::success();
}

// LinkedObject is an App::PropertyXLink: <XLink file="" name="Box" sub=""/> in this document,
// or with `file` another document's path, relative to this document's folder unless absolute
// (PropertyXLink::DocInfo::getDocPath: QDir::cleanPath of the folder joined with it). `sub`
// names objects inside the linked one, dot-separated ("Part.Box."); elements (Face1) are ignored.
Status Reader::resolve_link(size_t i, Reader*& target_doc, size_t& linked, size_t& target, Affine& sub_frame) {
    target_doc = nullptr;
    sub_frame = Affine{};
    const FcObject& o = doc.objects[i];
    auto it = o.properties.find(o.has("LinkedObject") ? "LinkedObject" : "Base");  // Base: Draft link arrays
    if (it == o.properties.end()) return Status::success();
    pugi::xml_node x = it->second.first_child();
    std::string file = x.attribute("file").value();
    std::string name = std::string(x.name()) == "Link" ? x.attribute("value").value() : x.attribute("name").value();
    if (name.empty()) return Status::success();  // an unset link shows nothing
    target_doc = this;
    if (!file.empty()) {
        namespace fs = std::filesystem;
        std::error_code ec;
        fs::path base = fs::absolute(fs::path(archive.path()), ec).parent_path();
        fs::path full = (fs::path(file).is_absolute() ? fs::path(file) : base / file).lexically_normal();
        if (!fs::is_regular_file(full, ec))
            return Status::error(where(i), "links to '" + name + "' in '" + file + "', but '" + full.string() +
                                               "' does not exist");
        fs::path canonical = fs::weakly_canonical(full, ec);
        Status st = session.open(ec ? full.string() : canonical.string(), where(i), target_doc);
        if (!st.ok) return st;
    }
    auto found = target_doc->doc.index.find(name);
    if (found == target_doc->doc.index.end())
        return Status::error(where(i), "links to object '" + name + "', which '" + target_doc->archive.path() + "' does not have");
    linked = target = found->second;
    std::string sub = x.attribute("sub").value();
    // Each named object inside the previous one; the intermediate ones place what they hold.
    size_t at = 0;
    while (at < sub.size()) {
        size_t dot = sub.find('.', at);
        if (dot == std::string::npos) break;  // a trailing element name, not an object
        std::string part = sub.substr(at, dot - at);
        at = dot + 1;
        auto next = target_doc->doc.index.find(part);
        if (part.empty() || next == target_doc->doc.index.end()) break;
        if (next->second == target) continue;
        if (target != linked) {
            Affine p;
            Status st = read_placement(target_doc->doc.objects[target], target_doc->where(target), p);
            if (!st.ok) return st;
            sub_frame = sub_frame * p;
        }
        target = next->second;
    }
    return Status::success();
}

// An App::Link shows its target at LinkPlacement (its Placement, kept equal), scaled by
// ScaleVector; the target's own Placement comes on top only with LinkTransform
// (LinkBaseExtension::getTransform and extensionGetSubObject). A link array (ElementCount > 0)
// shows one instance per element: the element objects' own placements and Scale when the
// array keeps them (ShowElement), else PlacementList and ScaleList; VisibilityList hides some.
Status Reader::show_link(size_t i, const Affine& frame, std::vector<LinkHop>& path, std::vector<uint32_t>& roots) {
    for (size_t k = 0; k < path.size(); ++k)
        if (path[k].doc == this && path[k].object == i) {
            path.push_back({this, i});
            std::string chain = path_name(path, k);
            path.pop_back();
            return Status::error(where(i), "cyclic link: " + chain);
        }
    if (path.size() >= kMaxLinkDepth)
        return Status::error(where(i), "links nested deeper than " + std::to_string(kMaxLinkDepth) + ": " + path_name(path, 0));
    path.push_back({this, i});
    Status st = [&]() -> Status {
        const FcObject& o = doc.objects[i];
        Reader* td = nullptr;
        size_t linked = 0, target = 0;
        Affine between;
        Status s = resolve_link(i, td, linked, target, between);
        if (!s.ok || !td) return s;
        Affine placement, linked_placement;
        s = read_placement(o, where(i), placement, o.has("LinkPlacement") ? "LinkPlacement" : "Placement");
        if (s.ok) s = read_placement(td->doc.objects[linked], td->where(linked), linked_placement);
        if (!s.ok) return s;
        auto scale_of = [&](size_t object, Vec3& scale) -> Status {
            const FcObject& x = doc.objects[object];
            scale = {1, 1, 1};
            if (x.has("ScaleVector")) return read_vector_or(x, "ScaleVector", where(object), scale, scale);
            if (!x.has("Scale")) return Status::success();
            Status r = read_float(x, "Scale", where(object), scale.x);
            scale.y = scale.z = scale.x;
            return r;
        };
        Vec3 scale;
        if (s = scale_of(i, scale); !s.ok) return s;
        // Without LinkTransform the target's own Placement is replaced by the link's; show()
        // applies the target's placement (or its stored shape carries it), so it is undone here.
        const bool transform = read_bool_or(o, "LinkTransform", false);
        Affine fix = target == linked ? (transform ? Affine{} : inverse(linked_placement))
                                      : (transform ? linked_placement * between : between);
        auto instance = [&](const Affine& at, Vec3 s3) -> Status {
            if (s3.x == 0 || s3.y == 0 || s3.z == 0) {
                warn(i, "a scale of zero shows nothing");
                return Status::success();
            }
            if (++session.instances > options.limits.nodes) {
                Status lim = check_nodes(options.limits, session.instances, where(i));
                lim.message = "link instances (arrays of arrays multiply): " + lim.message;
                return lim;
            }
            return td->show(target, at * Affine::scaling(s3) * fix, path, roots);
        };
        long count = 0;
        const char* count_property = o.has("ElementCount") ? "ElementCount" : "Count";
        if (o.has(count_property)) s = read_int(o, count_property, where(i), count);
        if (!s.ok) return s;
        if (count <= 0) return instance(frame * placement, scale);
        Affine base = frame * placement * Affine::scaling(scale);
        const std::vector<char> visible = read_bool_list(o, "VisibilityList");
        std::vector<std::vector<double>> placements, scales;
        if (s = read_list_file(archive, o, "PlacementList", "PlacementList", 7, where(i), placements); !s.ok) return s;
        if (s = read_list_file(archive, o, "ScaleList", "VectorList", 3, where(i), scales); !s.ok) return s;
        const std::vector<size_t>& elements = nodes[i].children;
        for (long k = 0; k < count; ++k) {
            if (size_t(k) < visible.size() && !visible[size_t(k)]) continue;
            Affine at;
            Vec3 s3{1, 1, 1};
            if (size_t(k) < elements.size()) {
                const FcObject& e = doc.objects[elements[size_t(k)]];
                s = read_placement(e, where(elements[size_t(k)]), at, e.has("LinkPlacement") ? "LinkPlacement" : "Placement");
                // An element scales by its Scale; FreeCAD 0.20 leaves an element's ScaleVector
                // (hidden in its property view) out of the shape (Part.getShape, checked in
                // the links fixture).
                if (s.ok && e.has("Scale")) s = read_float(e, "Scale", where(elements[size_t(k)]), s3.x), s3.y = s3.z = s3.x;
                if (!s.ok) return s;
            } else {
                if (size_t(k) < placements.size()) at = placement_of(placements[size_t(k)]);
                if (size_t(k) < scales.size()) s3 = {scales[size_t(k)][0], scales[size_t(k)][1], scales[size_t(k)][2]};
            }
            if (s = instance(base * at, s3); !s.ok) return s;
        }
        return Status::success();
    }();
    path.pop_back();
    return st;
}

}  // namespace csgray::freecad::reading
