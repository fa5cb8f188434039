#include "optimizer/positive_form.h"

#include <algorithm>

#include <tbb/parallel_for.h>

namespace csgray::optimizer {

PositiveTree to_positive(const BinaryTree& in) {
    PositiveTree out;
    if (in.root == kNoIndex) return out;
    out.nodes.reserve(in.nodes.size());
    std::vector<int32_t> object_of(in.objects.empty() ? 0 : in.nodes.size(), -1);
    for (size_t k = 0; k < in.objects.size(); ++k)
        if (in.objects[k] != kNoIndex) object_of[in.objects[k]] = int32_t(k);
    out.objects.assign(in.objects.size(), kNoIndex);
    struct Item {
        uint32_t node;
        bool negate;
        uint32_t parent;
        bool is_right;
    };
    std::vector<Item> stack{{in.root, false, kNoIndex, false}};
    while (!stack.empty()) {
        Item it = stack.back();
        stack.pop_back();
        const BinaryNode& n = in.nodes[it.node];
        uint32_t index = uint32_t(out.nodes.size());
        PositiveNode p;
        if (n.kind == NodeKind::Leaf) {
            p.primitive = n.primitive;
            p.negated = it.negate;
            p.box = n.box;
        } else {
            bool negate_left = it.negate, negate_right = it.negate;
            NodeKind kind = n.kind;
            if (kind == NodeKind::Difference) {
                // x - y = x ∩ ¬y
                kind = NodeKind::Intersection;
                negate_right = !negate_right;
            }
            // De Morgan: a complement swaps the operation and moves to both children.
            if (it.negate) kind = kind == NodeKind::Union ? NodeKind::Intersection : NodeKind::Union;
            p.kind = kind;
            stack.push_back({n.right, negate_right, index, true});
            stack.push_back({n.left, negate_left, index, false});
        }
        if (!object_of.empty() && object_of[it.node] >= 0) {
            p.object = object_of[it.node];
            out.objects[size_t(p.object)] = index;
        }
        out.nodes.push_back(p);
        if (it.parent != kNoIndex) (it.is_right ? out.nodes[it.parent].right : out.nodes[it.parent].left) = index;
        else out.root = index;
    }
    return out;
}

namespace {

// A converted subtree: the general-form node, and whether the positive subtree equals its
// complement. kNoIndex as node means the empty set (complemented: everything).
struct General {
    uint32_t node = kNoIndex;
    bool complement = false;
};

using Nodes = std::vector<BinaryNode>;

uint32_t add(Nodes& out, NodeKind kind, uint32_t l, uint32_t r) {
    const Box& lb = out[l].box;
    const Box& rb = out[r].box;
    if (kind == NodeKind::Difference && overlap(lb, rb).empty()) return l;  // the cutter removes nothing
    Box box = kind == NodeKind::Union ? merge(lb, rb) : kind == NodeKind::Intersection ? overlap(lb, rb) : lb;
    if (box.empty()) return kNoIndex;
    out.push_back({kind, l, r, kNoIndex, box});
    return uint32_t(out.size() - 1);
}

// Combine two converted children under a positive-form operation.
General combine(Nodes& out, NodeKind op, General a, General b) {
    // Empty operands: ∅ ∪ x = x, ∅ ∩ x = ∅; a complemented ∅ is the universe U: U ∪ x = U, U ∩ x = x.
    auto is_empty = [](General g) { return g.node == kNoIndex && !g.complement; };
    auto is_universe = [](General g) { return g.node == kNoIndex && g.complement; };
    if (op == NodeKind::Union) {
        if (is_empty(a)) return b;
        if (is_empty(b)) return a;
        if (is_universe(a) || is_universe(b)) return {kNoIndex, true};
    } else {
        if (is_empty(a) || is_empty(b)) return {};
        if (is_universe(a)) return b;
        if (is_universe(b)) return a;
    }
    if (op == NodeKind::Intersection) {
        if (!a.complement && !b.complement) return {add(out, NodeKind::Intersection, a.node, b.node), false};
        if (!a.complement) return {add(out, NodeKind::Difference, a.node, b.node), false};  // a ∩ ¬b = a - b
        if (!b.complement) return {add(out, NodeKind::Difference, b.node, a.node), false};
        return {add(out, NodeKind::Union, a.node, b.node), true};  // ¬a ∩ ¬b = ¬(a ∪ b)
    }
    if (!a.complement && !b.complement) return {add(out, NodeKind::Union, a.node, b.node), false};
    // a ∪ ¬b = ¬(b - a); a difference with an empty result is the empty set, so its complement is U.
    if (!a.complement) {
        uint32_t d = add(out, NodeKind::Difference, b.node, a.node);
        return {d, true};
    }
    if (!b.complement) return {add(out, NodeKind::Difference, a.node, b.node), true};
    uint32_t i = add(out, NodeKind::Intersection, a.node, b.node);  // ¬a ∪ ¬b = ¬(a ∩ b)
    return {i, true};
}

// Converts the nodes of `order` (a post-order), appending to `out`; result[n] indexes `out`.
void convert(const PositiveTree& in, const std::vector<uint32_t>& order, Nodes& out, std::vector<General>& result) {
    for (uint32_t n : order) {
        const PositiveNode& p = in.nodes[n];
        if (p.kind == NodeKind::Leaf) {
            out.push_back({NodeKind::Leaf, kNoIndex, kNoIndex, p.primitive, p.box});
            result[n] = {uint32_t(out.size() - 1), p.negated};
        } else {
            result[n] = combine(out, p.kind, result[p.left], result[p.right]);
        }
    }
}

}  // namespace

bool to_general(const PositiveTree& in, BinaryTree& out) {
    out.nodes.clear();
    out.objects.clear();
    out.root = kNoIndex;
    if (in.root == kNoIndex) return true;
    // Never more nodes than the positive form: growing by doubling would copy and fault in
    // twice the memory.
    out.nodes.reserve(in.nodes.size());
    std::vector<General> result(in.nodes.size());
    // Disjoint subtrees convert in parallel into parts of their own (a subtree's conversion
    // reads only its own nodes), which are then moved into place with their indices shifted;
    // the nodes above them follow serially. The serial pass was bound by cache misses.
    SubtreeCut cut = cut_below(in, 8);
    std::vector<std::vector<uint32_t>> orders(cut.subtrees.size());
    std::vector<Nodes> parts(cut.subtrees.size());
    tbb::parallel_for(size_t(0), cut.subtrees.size(), [&](size_t i) {
        orders[i] = post_order(in, cut.subtrees[i]);
        parts[i].reserve(orders[i].size());
        convert(in, orders[i], parts[i], result);
    });
    std::vector<size_t> offset(parts.size() + 1, 0);
    for (size_t i = 0; i < parts.size(); ++i) offset[i + 1] = offset[i] + parts[i].size();
    out.nodes.resize(offset.back());
    tbb::parallel_for(size_t(0), parts.size(), [&](size_t i) {
        const uint32_t shift = uint32_t(offset[i]);
        for (size_t k = 0; k < parts[i].size(); ++k) {
            BinaryNode b = parts[i][k];
            if (b.kind != NodeKind::Leaf) b.left += shift, b.right += shift;
            out.nodes[offset[i] + k] = b;
        }
        for (uint32_t n : orders[i])
            if (result[n].node != kNoIndex) result[n].node += shift;
        parts[i] = {};
    });
    convert(in, cut.top_post_order, out.nodes, result);
    General root = result[in.root];
    if (root.complement) return false;
    out.root = root.node;
    out.objects.assign(in.objects.size(), kNoIndex);
    for (size_t k = 0; k < in.objects.size(); ++k) {
        if (in.objects[k] == kNoIndex) continue;
        const General& g = result[in.objects[k]];
        if (g.complement) return false;  // a bounded object never comes back complemented
        out.objects[k] = g.node;
    }
    return true;
}

std::vector<uint32_t> post_order(const PositiveTree& t, uint32_t root) {
    std::vector<uint32_t> order;
    if (root == kNoIndex) root = t.root;
    if (root == kNoIndex) return order;
    std::vector<std::pair<uint32_t, bool>> stack{{root, false}};
    while (!stack.empty()) {
        auto [n, expanded] = stack.back();
        const PositiveNode& p = t.nodes[n];
        if (p.kind != NodeKind::Leaf && !expanded) {
            stack.back().second = true;
            stack.push_back({p.right, false});
            stack.push_back({p.left, false});
            continue;
        }
        stack.pop_back();
        order.push_back(n);
    }
    return order;
}

SubtreeCut cut_below(const PositiveTree& t, uint32_t depth) {
    SubtreeCut cut;
    if (t.root == kNoIndex) return cut;
    struct Item {
        uint32_t node, depth;
        bool expanded;
    };
    std::vector<Item> stack{{t.root, 0, false}};
    while (!stack.empty()) {
        Item& it = stack.back();
        const PositiveNode& p = t.nodes[it.node];
        if (it.depth == depth || p.kind == NodeKind::Leaf) {
            cut.subtrees.push_back(it.node);
            stack.pop_back();
        } else if (!it.expanded) {
            it.expanded = true;
            uint32_t d = it.depth + 1;
            stack.push_back({p.right, d, false});
            stack.push_back({p.left, d, false});
        } else {
            cut.top_post_order.push_back(it.node);
            stack.pop_back();
        }
    }
    return cut;
}

}  // namespace csgray::optimizer
