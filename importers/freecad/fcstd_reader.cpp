#include "importers/freecad/fcstd_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/limits.h"
#include "importers/freecad/fcstd_reader_state.h"

namespace csgray::freecad {

namespace reading {

void Reader::check_stored_shape(size_t i, double parameter_volume) {
    // A primitive used by several booleans is built once per use; its stored shape is read once.
    if (!stored_shape_checked.insert(i).second) return;
    TriangleMesh none;
    BrepInfo info;
    bool empty = false;
    if (!stored_brep(i, false, none, info, empty).ok || !info.has_solid) return;
    // FreeCAD's ellipsoid is a sphere under a non-uniform GTransform, which OCCT approximates by
    // B-splines whose volume is off by up to about 1% (sectors worst); other shapes are exact.
    double tolerance = doc.objects[i].type == "Part::Ellipsoid" ? 2e-2 : 1e-4;
    if (std::fabs(info.volume - parameter_volume) > tolerance * std::fmax(parameter_volume, info.volume))
        warn(i, "stored shape (volume " + std::to_string(info.volume) + ") disagrees with the parameters (volume " +
                    std::to_string(parameter_volume) + "); using the parameters, as a FreeCAD recompute would");
}

Status Reader::tessellated(size_t i, Tessellation*& out) {
    auto found = tessellations.find(i);
    if (found == tessellations.end()) {
        Tessellation t;
        Status st = stored_brep(i, true, t.mesh, t.info, t.empty_brep);
        if (!st.ok) return st;
        if (st = check_mesh_triangles(options.limits, t.mesh.triangles.size(), where(i)); !st.ok) return st;
        found = tessellations.emplace(i, std::move(t)).first;
    }
    out = &found->second;
    return Status::success();
}

Status Reader::shape_leaf(size_t i, const Affine& frame, uint32_t& node) {
    node = kNoIndex;
    auto cached = mesh_of.find(i);
    uint32_t shape = kNoIndex;
    if (cached != mesh_of.end()) {
        shape = cached->second;
    } else {
        Tessellation* t = nullptr;
        if (Status st = tessellated(i, t); !st.ok) return st;
        const TriangleMesh& read = tessellated_mesh(*t);
        if (!t->info.has_solid || read.triangles.empty()) {
            if (!t->empty_brep && nodes[i].role != Role::Body) warn(i, "stored shape has no solid; nothing to show");
            mesh_of[i] = kNoIndex;
            return Status::success();
        }
        warn_if_open(i, t->info);
        if (t->in_tree != kNoIndex) {
            shape = t->in_tree;
        } else {
            shape = uint32_t(tree.meshes.size());
            tree.meshes.push_back(std::move(t->mesh));
            t->mesh = {};
            t->in_tree = shape;
        }
        mesh_of[i] = shape;
    }
    if (shape != kNoIndex) node = stored_mesh_leaf(i, shape, frame);
    return Status::success();
}

void Reader::warn_if_open(size_t i, const BrepInfo& info) {
    if (info.open_edges)
        warn(i, "tessellated shape is not closed (" + std::to_string(info.open_edges) +
                    " unmatched edges); its inside may be wrong near them");
}

uint32_t Reader::stored_mesh_leaf(size_t i, uint32_t shape, const Affine& frame) {
    Primitive p;
    p.kind = PrimitiveKind::Mesh;
    p.shape = shape;
    p.transform = frame;  // the stored shape already includes the object's own Placement
    p.where = where(i);
    return maker.leaf(p);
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
        if (tree.nodes.size() > options.limits.nodes) {
            Status lim = check_nodes(options.limits, tree.nodes.size(), where(root));
            lim.message = "inputs shared by many booleans are copied per use: " + lim.message;
            return lim;
        }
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
            if (f.next == 0 && !shape_file(doc.objects[i]).empty() &&
                std::any_of(n.inputs.begin(), n.inputs.end(), [&](size_t c) { return !is_solid(nodes[c].role); })) {
                // An operand csgray cannot build (a link, a shape stored empty): the boolean's
                // own stored result, which carries its placement.
                uint32_t node;
                Status st = shape_leaf(i, f.frame, node);
                if (!st.ok) return st;
                finish(node);
                continue;
            }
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

}  // namespace reading

namespace reading {

Status Reader::load() {
    if (!archive.has("Document.xml"))
        return Status::error({archive.path()}, "archive has no Document.xml: not a FreeCAD document");
    std::string xml;
    Status st = archive.read("Document.xml", xml);
    if (!st.ok) return st;
    st = parse_document(xml, archive.path(), options.limits, options.document, doc);
    if (!st.ok) return st;
    read_gui_document();  // first: documents before FreeCAD 0.19 keep Visibility only there
    if (st = classify(); !st.ok) return st;
    if (st = check_cycles(); !st.ok) return st;
    if (st = check_containers(); !st.ok) return st;
    note_skipped();
    return Status::success();
}

}  // namespace reading

using reading::LinkHop;
using reading::Reader;
using reading::Session;

Status read_fcstd(Archive& archive, Tree& out, Diagnostics* warnings, const FcstdReadOptions& options) {
    out = Tree{};
    Session session{options, warnings, out};
    // Known to the session under its canonical path, so a link from another document back to
    // this one finds it (and a cycle through it is seen).
    std::error_code ec;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(archive.path(), ec);
    auto owned = std::make_unique<Reader>(session, archive);
    Reader& r = *owned;
    session.documents[ec ? archive.path() : canonical.string()] = std::move(owned);
    Status st = r.load();
    if (!st.ok) return st;
    // Every stored shape the shown objects need, read in parallel (fcstd_breps.cpp); what the
    // walk below reaches beyond that (through links) is read when it is reached.
    r.read_shapes_ahead();
    std::vector<LinkHop> path;
    std::vector<uint32_t> roots;
    st = r.show_document(path, roots);
    if (!st.ok) return st;
    if (roots.size() == 1) out.root = roots[0];
    else if (roots.size() > 1) out.root = out.add_operation(NodeKind::Union, roots);
    return Status::success();
}

Status read_fcstd_file(const std::string& path, Tree& out, Diagnostics* warnings,
                       const FcstdReadOptions& options) {
    std::unique_ptr<Archive> archive;
    Status st = Archive::open(path, options.limits, options.archive, archive);
    if (!st.ok) return st;
    return read_fcstd(*archive, out, warnings, options);
}

}  // namespace csgray::freecad
