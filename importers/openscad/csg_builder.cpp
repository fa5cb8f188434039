#include "importers/openscad/csg_builder.h"

#include <optional>
#include <unordered_map>
#include <string>
#include <utility>
#include <vector>

#include "core/limits.h"
#include "importers/openscad/csg_nodes.h"
#include "importers/openscad/csg_parser.h"
#include "geometry/polyhedron.h"
#include "importers/openscad/torus_pattern.h"

namespace csgray::openscad {

bool is_csg_primitive(std::string_view name) {
    return name == "cube" || name == "sphere" || name == "cylinder" || name == "polyhedron";
}

bool is_csg_operation(std::string_view name) {
    return name == "group" || name == "union" || name == "intersection" || name == "difference" ||
           name == "render" || name == "color" || name == "multmatrix";
}

namespace {

bool is_primitive(std::string_view name) { return is_csg_primitive(name); }
bool is_operation(std::string_view name) { return is_csg_operation(name); }

std::string at_text(int line, int col) { return std::to_string(line) + ":" + std::to_string(col); }

// `!` makes the first marked statement, in file order, the whole model; `*` subtrees are never
// instantiated, so a `!` inside one does not count, while one inside `%` does. Checked with
// openscad 2021.01: `*union(){ !cube(1); } cube(2);` gives cube(2), `%union(){ !cube(1); }
// cube(2);` gives cube(1), and of two `!` the first wins (OpenSCAD warns "More than one Root
// Modifier"). The root's own `%` is ignored (`!%cube(1); cube(2);` gives cube(1)) and its
// ancestors' transforms do not apply (`multmatrix(translate 10) { !cube(1); }` is at the origin).
class RootFinder : public StatementSink {
public:
    explicit RootFinder(const ReadContext& diag) : diag_(diag) {}
    uint32_t root() const { return root_; }

    Status open(const Statement& s) override {
        uint32_t ordinal = ordinal_++;
        if (disabled_depth_ > 0 || (s.modifiers & kDisable)) {
            ++disabled_depth_;
        } else if (s.modifiers & kRoot) {
            if (root_ == kNoIndex) {
                root_ = ordinal;
                line_ = s.line;
                col_ = s.col;
            } else {
                diag_.warn(diag_.at(s), "more than one root modifier (!); using the one at " + at_text(line_, col_));
            }
        }
        return Status::success();
    }
    Status close(size_t) override {
        if (disabled_depth_ > 0) --disabled_depth_;
        return Status::success();
    }

private:
    const ReadContext& diag_;
    uint32_t ordinal_ = 0;
    uint32_t disabled_depth_ = 0;
    uint32_t root_ = kNoIndex;
    int line_ = 0, col_ = 0;
};

enum class Op { Union, Intersection, Difference };

// A child's result in OpenSCAD's terms. A `*` or `%` child is no child at all and is never
// recorded; an empty one (cube(0), group(), a singular multmatrix) is recorded, because
// intersection() and difference() treat it differently from an absent one.
struct Child {
    bool empty = true;
    uint32_t node = kNoIndex;
};

// An open operation whose children are still being read.
struct Frame {
    Op op = Op::Union;
    uint32_t transform = 0;  // into Builder::transforms_
    bool owns_transform = false;
    Color color;
    bool has_color = false;
    // OpenSCAD 2021.01 keeps the OUTERMOST valid colour: CSGTreeEvaluator::visit(ColorNode) does
    // `if (!state.color().isValid()) state.setColor(node.color)`. Checked with the real program
    // (preview PNG under xvfb): color([1,0,0]) color([0,0,1]) cube() is red, while an alpha-only
    // outer color() (channels -1) lets an inner one apply. render() evaluates its subtree to
    // plain geometry, so colours inside it are lost: color([0,0,1]) inside render() gives the
    // default yellow. Once final, no color() below changes the colour.
    bool color_final = false;
    std::vector<Child> children;
    // A frame of its own around a `#` or `%` statement (opened at statement depth
    // `overlay_depth`): its one result is an overlay, and for `#` also the parent's child.
    bool overlay = false;
    OverlayKind overlay_kind = OverlayKind::Highlight;
    uint32_t overlay_depth = 0;
};

class Builder : public StatementSink {
public:
    Builder(const ReadContext& diag, Tree& tree, uint32_t root, std::string_view text,
            const SubtreeEvaluator* evaluate, bool faceted, std::vector<OverlayTree>* overlays)
        : diag_(diag), tree_(tree), root_(root), mode_(root == kNoIndex ? Mode::Model : Mode::Before),
          text_(text), evaluate_(evaluate && *evaluate ? evaluate : nullptr), faceted_(faceted),
          overlays_(overlays) {
        transforms_.push_back(Affine{});
        frames_.emplace_back();  // the file itself: an implicit group
    }

    Status open(const Statement& s) override;
    Status close(size_t end) override;
    void finish() {
        while (!frames_.empty()) finish_top();
    }
    // The overlays' subtrees, each copied out of the tree into one of its own.
    void extract_overlays();
    // Whether the statement being built lies inside a `#` or `%` subtree.
    bool inside_overlay() const {
        for (const Frame& f : frames_)
            if (f.overlay) return true;
        return false;
    }

private:
    // Before / After: outside the `!` root, where statements only count for input_index.
    enum class Mode { Before, Model, After };

    const ReadContext& diag_;
    Tree& tree_;
    const uint32_t root_;
    Mode mode_;
    uint32_t ordinal_ = 0;          // statements opened so far
    uint32_t depth_ = 0;            // statements open now
    uint32_t root_depth_ = 0;       // depth_ outside the `!` root
    uint32_t skip_depth_ = 0;       // > 0 inside a subtree that contributes nothing more
    bool skipping_primitive_ = false;
    bool warned_children_ = false;
    std::string_view skipped_name_;
    int skipped_line_ = 0, skipped_col_ = 0;
    uint32_t next_input_index_ = 0;
    std::vector<Affine> transforms_;  // a stack: only multmatrix frames push
    std::vector<Frame> frames_;       // the explicit stack of open operations
    std::string_view text_;
    const SubtreeEvaluator* evaluate_;  // null: unsupported subtrees are errors
    bool faceted_ = false;              // Fidelity::Faceted: spheres and cylinders as OpenSCAD's facets
    // The statement being skipped that its close still has to turn into geometry: an
    // unsupported one, for evaluate_; or a rotate_extrude that may be a torus (torus_pattern.h),
    // whose body is kept until its close decides.
    enum class Pending { None, External, Torus };
    Pending pending_ = Pending::None;
    Statement pending_statement_;
    uint32_t pending_input_index_ = 0;
    std::vector<NestedStatement> torus_body_;
    std::vector<OverlayTree>* overlays_;  // null: no overlays wanted
    std::vector<std::pair<OverlayKind, uint32_t>> overlay_roots_;  // nodes of tree_, in file order

    void open_overlay(OverlayKind kind) {
        push(Op::Union);
        frames_.back().overlay = true;
        frames_.back().overlay_kind = kind;
        frames_.back().overlay_depth = depth_;
    }

    Status finish_external(size_t end);
    Status finish_torus_candidate(size_t end);
    // The leaf `p` becomes a child of the innermost open operation, in its colour.
    void add_leaf_child(Primitive p, SourceLocation where, uint32_t input_index);

    void skip_subtree(const Statement& s, bool primitive) {
        skip_depth_ = 1;
        skipping_primitive_ = primitive;
        warned_children_ = false;
        skipped_name_ = s.name;
        skipped_line_ = s.line;
        skipped_col_ = s.col;
    }
    void push(Op op) {
        const Frame& parent = frames_.back();
        Frame f;
        f.op = op;
        f.transform = parent.transform;
        f.color = parent.color;
        f.has_color = parent.has_color;
        f.color_final = parent.color_final;
        frames_.push_back(std::move(f));
    }
    Status operation(const Statement& s);
    Status primitive(const Statement& s, uint32_t input_index);
    void finish_top();
    Child combine(Op op, const std::vector<Child>& children);
};

Status Builder::open(const Statement& s) {
    const uint32_t ordinal = ordinal_++;
    const uint32_t input_index = next_input_index_;
    // Ids stay stable whatever is skipped; an evaluated subtree's mesh gets its own id, since
    // it may contain no primitive at all (linear_extrude() { square(); }), and the statements
    // inside it none: it is one leaf, whether csgray or openscad evaluates it.
    const bool inside_one_leaf = skip_depth_ > 0 && pending_ != Pending::None;
    if (!inside_one_leaf && (is_primitive(s.name) || (evaluate_ && !is_operation(s.name)))) ++next_input_index_;
    ++depth_;
    // Statements bound the nodes built (one each at most); both checked before building.
    if (Status lim = check_nodes(diag_.limits, uint64_t(ordinal) + 1, diag_.at(s)); !lim.ok) return lim;
    if (Status lim = check_depth(diag_.limits, depth_, diag_.at(s)); !lim.ok) return lim;
    if (mode_ == Mode::Before && ordinal == root_) {
        mode_ = Mode::Model;
        root_depth_ = depth_ - 1;
    }
    if (mode_ != Mode::Model) return Status::success();
    if (skip_depth_ > 0) {
        if (pending_ == Pending::Torus && torus_body_.size() <= kTorusPatternMaxStatements)
            torus_body_.push_back({skip_depth_, s});  // depth 1 = a direct child
        if (++skip_depth_ == 2 && skipping_primitive_ && !warned_children_) {
            // OpenSCAD's primitives never instantiate their children.
            diag_.warn(diag_.at(skipped_line_, skipped_col_),
                       "ignoring the children of '" + std::string(skipped_name_) + "'");
            warned_children_ = true;
        }
        return Status::success();
    }
    const bool is_root = ordinal == root_;
    const bool background = (s.modifiers & kBackground) && !is_root;
    if ((s.modifiers & kDisable) || (background && !overlays_)) {
        // Verified: a `*` or `%` child is not "the first child" of difference() (difference()
        // { %cube(3); cube(2); cube([1,1,3]); } is cube(2) minus the bar) and does not empty an
        // intersection(). Nothing inside is checked: OpenSCAD never makes it part of the model.
        skip_subtree(s, false);
        return Status::success();
    }
    // A `%` subtree is built as any other, into a frame whose result its parent never sees (so
    // it still is no child at all); a `#` one's result goes to both.
    if (background) open_overlay(OverlayKind::Background);
    else if ((s.modifiers & kHighlight) && overlays_) open_overlay(OverlayKind::Highlight);
    if (is_primitive(s.name)) return primitive(s, input_index);
    if (s.name == "rotate_extrude" && !faceted_) {
        // Faceted, openscad's own facets are wanted, so only the smooth fidelity looks for tori.
        if (!evaluate_) ++next_input_index_;  // an id of its own either way
        skip_subtree(s, false);
        pending_ = Pending::Torus;
        pending_statement_ = s;
        pending_input_index_ = input_index;
        torus_body_.clear();
        return Status::success();
    }
    if (evaluate_ && !is_operation(s.name)) {
        skip_subtree(s, false);  // its body is OpenSCAD's to evaluate, not ours to read
        pending_ = Pending::External;
        pending_statement_ = s;
        pending_input_index_ = input_index;
        return Status::success();
    }
    return operation(s);
}

Status Builder::close(size_t end) {
    --depth_;
    if (mode_ != Mode::Model) return Status::success();
    if (skip_depth_ > 0) {
        if (--skip_depth_ == 0 && pending_ != Pending::None) {
            Status st = pending_ == Pending::External ? finish_external(end) : finish_torus_candidate(end);
            if (!st.ok) return st;
        }
    } else {
        finish_top();
    }
    if (!frames_.empty() && frames_.back().overlay && frames_.back().overlay_depth == depth_ + 1) finish_top();
    if (root_ != kNoIndex && depth_ == root_depth_) {
        finish();
        mode_ = Mode::After;
    }
    return Status::success();
}

Status Builder::operation(const Statement& s) {
    const std::string_view name = s.name;
    if (name == "group" || name == "union") {
        push(Op::Union);
    } else if (name == "intersection") {
        push(Op::Intersection);
    } else if (name == "difference") {
        push(Op::Difference);
    } else if (name == "render") {
        push(Op::Union);
        frames_.back().color_final = true;
    } else if (name == "color") {
        std::optional<Color> c = read_color(s, diag_);
        push(Op::Union);
        Frame& f = frames_.back();
        if (c && !f.color_final) {
            f.color = *c;
            f.has_color = true;
            f.color_final = true;
        }
    } else if (name == "multmatrix") {
        Affine m;
        Status st = read_multmatrix(s, diag_, m);
        if (!st.ok) return st;
        Affine composed = transforms_[frames_.back().transform] * m;
        if (!is_invertible(m) || !is_invertible(composed)) {
            // OpenSCAD drops a 3D object scaled by 0 ("Scaling a 3D object with 0 - removing
            // object"); verified that such a child still counts: it empties a difference() whose
            // first child it is, and is ignored by union().
            diag_.warn(diag_.at(s), is_invertible(m) ? "the combined transform is singular; its children are empty"
                                                  : "multmatrix is singular; its children are empty, as in OpenSCAD");
            frames_.back().children.push_back(Child{});
            skip_subtree(s, false);
            return Status::success();
        }
        push(Op::Union);
        transforms_.push_back(composed);
        frames_.back().transform = uint32_t(transforms_.size() - 1);
        frames_.back().owns_transform = true;
    } else {
        return Status::error(diag_.at(s), "'" + std::string(name) + "' is not supported yet");
    }
    return Status::success();
}

Status Builder::primitive(const Statement& s, uint32_t input_index) {
    Solid solid;
    Status st;
    if (s.name == "cube") st = read_cube(s, diag_, solid);
    else if (s.name == "sphere") st = read_sphere(s, diag_, solid, faceted_);
    else if (s.name == "cylinder") st = read_cylinder(s, diag_, solid, faceted_);
    else st = read_polyhedron(s, diag_, solid);
    if (!st.ok) return st;
    skip_subtree(s, true);  // its children, and its own close()

    Frame& parent = frames_.back();
    Child result;
    if (!solid.empty) {
        Primitive p;
        p.kind = solid.kind;
        p.transform = transforms_[parent.transform] * solid.local;
        if (!is_invertible(p.transform)) {
            diag_.warn(diag_.at(s), "the transform of '" + std::string(s.name) +
                                        "' is singular or not finite; it is empty");
            parent.children.push_back(result);
            return Status::success();
        }
        p.cone_r0 = solid.cone_r0;
        p.cone_r1 = solid.cone_r1;
        if (solid.kind == PrimitiveKind::ConvexPolyhedron) {
            p.shape = uint32_t(tree_.polyhedra.size());
            tree_.polyhedra.push_back(std::move(solid.polyhedron.convex));
        } else if (solid.kind == PrimitiveKind::Mesh) {
            p.shape = uint32_t(tree_.meshes.size());
            tree_.meshes.push_back(std::move(solid.polyhedron.mesh));
        }
        add_leaf_child(std::move(p), diag_.at(s), input_index);
        return Status::success();
    }
    parent.children.push_back(result);
    return Status::success();
}

void Builder::add_leaf_child(Primitive p, SourceLocation where, uint32_t input_index) {
    Frame& parent = frames_.back();
    p.color = parent.color;
    p.has_color = parent.has_color;
    p.where = std::move(where);
    p.input_index = input_index;
    Child result;
    result.empty = false;
    result.node = tree_.add_leaf(std::move(p));
    parent.children.push_back(result);
}

// The unsupported subtree just closed becomes one Mesh leaf placed by its parent's transform
// and coloured by its parent's colour (OpenSCAD's own colours inside are lost, as in render()).
Status Builder::finish_external(size_t end) {
    pending_ = Pending::None;
    const Statement& s = pending_statement_;
    const SourceLocation where = diag_.at(s);
    EvaluatedSubtree result;
    Status st = (*evaluate_)(text_.substr(s.begin, end - s.begin), where, result);
    if (!st.ok) return st;
    if (result.kind != EvaluatedSubtree::Kind::Solid || result.parts.empty()) {
        frames_.back().children.push_back(Child{});
        return Status::success();
    }
    // Several parts (a Minkowski sum of convex pieces) are their union, traced as CSG.
    const bool several = result.parts.size() > 1;
    if (several) push(Op::Union);
    for (TriangleMesh& mesh : result.parts) {
        // Meshes from openscad or an import may be open: said, as for csgray's own polyhedra.
        const geometry::EdgeReport edges = geometry::check_edges(mesh.triangles);
        if (!edges.closed())
            diag_.warn(where, "the mesh of '" + std::string(s.name) + "' is not closed (" + std::to_string(edges.boundary) +
                                  " boundary and " + std::to_string(edges.nonmanifold) +
                                  " non-manifold edges); inside and outside may be wrong where it is open");
        Primitive p;
        p.kind = PrimitiveKind::Mesh;
        p.transform = transforms_[frames_.back().transform];
        p.shape = uint32_t(tree_.meshes.size());
        tree_.meshes.push_back(std::move(mesh));
        add_leaf_child(std::move(p), where, pending_input_index_);
    }
    if (several) finish_top();
    return Status::success();
}

Status Builder::finish_torus_candidate(size_t end) {
    pending_ = Pending::None;
    const Statement& s = pending_statement_;
    std::optional<TorusShape> torus = match_torus(s, torus_body_, diag_.file);
    if (!torus) {
        if (!evaluate_)
            return Status::error(diag_.at(s), "'rotate_extrude' is supported only as a torus (one circle, off the "
                                              "axis by at least its radius, swept a full turn) unless openscad "
                                              "evaluates it");
        return finish_external(end);
    }
    Frame& parent = frames_.back();
    Primitive p;
    p.kind = PrimitiveKind::Torus;
    p.transform = transforms_[parent.transform] * torus->local;
    p.torus_minor = torus->minor;
    if (!is_invertible(p.transform)) {
        diag_.warn(diag_.at(s), "the transform of the torus is singular or not finite; it is empty");
        parent.children.push_back(Child{});
        return Status::success();
    }
    add_leaf_child(std::move(p), diag_.at(s), pending_input_index_);
    return Status::success();
}

void Builder::finish_top() {
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    if (f.owns_transform) transforms_.pop_back();
    Child r = combine(f.op, f.children);
    if (f.overlay) {
        if (!r.empty) overlay_roots_.push_back({f.overlay_kind, r.node});
        if (f.overlay_kind == OverlayKind::Background) return;
    }
    if (frames_.empty()) tree_.root = r.empty ? kNoIndex : r.node;
    else frames_.back().children.push_back(r);
}

// Empty children, as OpenSCAD 2021.01 treats them (GeometryEvaluator::applyToChildren3D and
// CGALUtils::applyOperator). Verified with `openscad -o out.stl in.csg` (2021.01), where an
// empty result writes no file and prints "Current top level object is empty.":
//   difference() { cube([0,1,1]); cube(2); }            -> empty: the first child is empty
//   difference() { group(); cube(2); cube([1,1,3]); }   -> empty: an empty group() counts too
//   difference() { union() {} / intersection() {} / render() {} / color(c) {} /
//                  multmatrix(I) {} / group() { %cube(3); } / group() { *cube(3); }; cube(2); }
//                                                       -> all empty
//   difference() { cube(2); group(); }                  -> cube(2): empty subtrahends vanish
//   intersection() { cube(2); cube([0,1,1]); }          -> empty
//   intersection() { cube(2); group(); }                -> empty
//   union() { group(); cube(2); }, group(); cube(2);    -> cube(2)
//   intersection() { group(); }, difference() { group(); } -> empty
// A single remaining child passes through unchanged: no one-child operation nodes.
Child Builder::combine(Op op, const std::vector<Child>& children) {
    std::vector<uint32_t> nodes;
    switch (op) {
        case Op::Union:
            for (const Child& c : children)
                if (!c.empty) nodes.push_back(c.node);
            break;
        case Op::Intersection:
            for (const Child& c : children) {
                if (c.empty) return Child{};
                nodes.push_back(c.node);
            }
            break;
        case Op::Difference:
            if (children.empty() || children[0].empty) return Child{};
            for (const Child& c : children)
                if (!c.empty) nodes.push_back(c.node);
            break;
    }
    if (nodes.empty()) return Child{};
    if (nodes.size() == 1) return Child{false, nodes[0]};
    NodeKind kind = op == Op::Union ? NodeKind::Union
                    : op == Op::Intersection ? NodeKind::Intersection
                                             : NodeKind::Difference;
    return Child{false, tree_.add_operation(kind, std::move(nodes))};
}

// Copies without recursion: a subtree may be as deep as the model.
void Builder::extract_overlays() {
    if (!overlays_) return;
    for (const auto& [kind, top] : overlay_roots_) {
        OverlayTree o;
        o.kind = kind;
        Tree& t = o.tree;
        std::vector<uint32_t> order{top};  // pre-order: parents before children
        for (size_t i = 0; i < order.size(); ++i)
            for (uint32_t c : tree_.nodes[order[i]].children) order.push_back(c);
        t.nodes.resize(order.size());
        std::unordered_map<uint32_t, uint32_t> index;
        for (size_t i = 0; i < order.size(); ++i) index[order[i]] = uint32_t(i);
        for (size_t i = 0; i < order.size(); ++i) {
            const TreeNode& n = tree_.nodes[order[i]];
            TreeNode& m = t.nodes[i];
            m.kind = n.kind;
            for (uint32_t c : n.children) m.children.push_back(index[c]);
            if (n.kind != NodeKind::Leaf) continue;
            Primitive p = tree_.primitives[n.primitive];
            if (p.kind == PrimitiveKind::ConvexPolyhedron) {
                t.polyhedra.push_back(tree_.polyhedra[p.shape]);
                p.shape = uint32_t(t.polyhedra.size() - 1);
            } else if (p.kind == PrimitiveKind::Mesh) {
                t.meshes.push_back(tree_.meshes[p.shape]);
                p.shape = uint32_t(t.meshes.size() - 1);
            }
            m.primitive = uint32_t(t.primitives.size());
            t.primitives.push_back(std::move(p));
        }
        t.root = 0;
        overlay_colored(o);
        overlays_->push_back(std::move(o));
    }
}

}  // namespace

Status build_tree(std::string_view text, int max_value_depth, const ReadContext& diag, Tree& out,
                  const SubtreeEvaluator* evaluate, bool faceted, std::vector<OverlayTree>* overlays) {
    out = Tree{};
    if (overlays) overlays->clear();
    uint32_t root = kNoIndex;
    // Exports rarely contain `!`; only then is a first pass needed to know where the model is.
    if (text.find('!') != std::string_view::npos) {
        RootFinder finder(diag);
        Status s = parse_statements(text, diag.file, max_value_depth, finder, nullptr);
        if (!s.ok) return s;
        root = finder.root();
    }
    const size_t warned = diag.warnings ? diag.warnings->size() : 0;
    Builder builder(diag, out, root, text, evaluate, faceted, overlays);
    Status s = parse_statements(text, diag.file, max_value_depth, builder, diag.warnings);
    if (!s.ok && overlays && builder.inside_overlay()) {
        // A `%` part is no part of the model, and a `#` one is drawn plain without its overlay:
        // one that cannot be built must not stop a model that never needed it. Built again
        // without overlays (evaluated subtrees come from the evaluator's cache).
        if (diag.warnings) diag.warnings->resize(warned);  // the second pass says them again
        diag.warn(s.where, "the # and % parts are not drawn as OpenSCAD's preview draws them: " + s.message);
        return build_tree(text, max_value_depth, diag, out, evaluate, faceted, nullptr);
    }
    if (!s.ok) return s;
    builder.finish();
    builder.extract_overlays();
    return Status::success();
}

}  // namespace csgray::openscad
