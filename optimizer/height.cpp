#include "optimizer/height.h"

#include <algorithm>
#include <cmath>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace csgray::optimizer {

namespace {

const Box kEverything{{-kInfinity, -kInfinity, -kInfinity}, {kInfinity, kInfinity, kInfinity}};

bool bounded(const Box& b) { return !b.empty() && is_finite(b.min) && is_finite(b.max); }

// X ⊆ Y when X's box misses the box of Y's complement. The boxes are grown by a relative
// margin first: the tracers intersect primitives in float, so surfaces that merely touch in
// double arithmetic must not count as separated.
bool contained(const Box& inner_x, const Box& outer_y) {
    if (inner_x.empty()) return true;  // X is empty
    if (!bounded(inner_x) || !bounded(outer_y)) return false;
    auto grow = [](const Box& b) {
        Vec3 e = b.extent();
        double mag = std::max({std::fabs(b.min.x), std::fabs(b.min.y), std::fabs(b.min.z), std::fabs(b.max.x),
                               std::fabs(b.max.y), std::fabs(b.max.z)});
        double pad = 1e-4 * (std::max({e.x, e.y, e.z}) + mag) + 1e-12;
        return Box{b.min - Vec3{pad, pad, pad}, b.max + Vec3{pad, pad, pad}};
    };
    return overlap(grow(inner_x), grow(outer_y)).empty();
}

}  // namespace

RotationCounts minimize_height(PositiveTree& t, bool type2, std::vector<Box>& inner) {
    if (t.root == kNoIndex) return {};
    std::vector<uint32_t> h(t.nodes.size(), 0);
    // Type 2 needs, per node, a box containing its set (`inner`) and one containing its
    // complement (`outer`); everything when nothing better is known.
    // update() writes every node before it is read (post-order), so the buffers need no reset.
    inner.resize(type2 ? t.nodes.size() : 0);
    std::vector<Box> outer(type2 ? t.nodes.size() : 0);
    auto update = [&](uint32_t n) {
        const PositiveNode& p = t.nodes[n];
        if (p.kind == NodeKind::Leaf) {
            h[n] = 0;
            if (type2) inner[n] = p.negated ? kEverything : p.box, outer[n] = p.negated ? p.box : kEverything;
            return;
        }
        h[n] = 1 + std::max(h[p.left], h[p.right]);
        if (!type2) return;
        if (p.kind == NodeKind::Union) {
            // X ∪ Y is inside either's box; its complement ¬X ∩ ¬Y inside both complements' boxes.
            inner[n] = merge(inner[p.left], inner[p.right]);
            outer[n] = overlap(outer[p.left], outer[p.right]);
        } else {
            inner[n] = overlap(inner[p.left], inner[p.right]);
            outer[n] = merge(outer[p.left], outer[p.right]);
        }
    };
    // One rotation at n, if one lowers it; returns the node whose subtree changed (N2), or
    // kNoIndex when none applies.
    auto rotate_once = [&](uint32_t n, RotationCounts& counts) -> uint32_t {
        update(n);
        PositiveNode& n1 = t.nodes[n];
        if (n1.kind == NodeKind::Leaf) return kNoIndex;
        // Make the right child the heavy one (commutativity), so one shape covers both.
        if (h[n1.left] > h[n1.right]) std::swap(n1.left, n1.right);
        uint32_t t1 = n1.left, n2 = n1.right;
        PositiveNode& child = t.nodes[n2];
        // A rotation changes N2's set: never through an object's root.
        if (child.kind == NodeKind::Leaf || child.object >= 0) return kNoIndex;
        const bool same = child.kind == n1.kind;
        if (!same && !type2) return kNoIndex;
        if (h[child.left] < h[child.right]) std::swap(child.left, child.right);
        uint32_t t3 = child.left, t4 = child.right;
        // After: N1 = o'(T3, N2'), N2' = o(T1, T4).
        uint32_t new_n2 = 1 + std::max(h[t1], h[t4]);
        uint32_t new_h = 1 + std::max(h[t3], new_n2);
        if (new_h >= h[n]) return kNoIndex;
        if (!same) {
            // T1 ∪ (T3 ∩ T4) = T3 ∩ (T1 ∪ T4) needs T1 ⊆ T3; T1 ∩ (T3 ∪ T4) = T3 ∪ (T1 ∩ T4)
            // needs T3 ⊆ T1.
            bool ok = n1.kind == NodeKind::Union ? contained(inner[t1], outer[t3]) : contained(inner[t3], outer[t1]);
            if (!ok) return kNoIndex;
            std::swap(n1.kind, child.kind);
        }
        child.left = t1;
        child.right = t4;
        n1.left = t3;
        n1.right = n2;
        // h, inner and outer of N2 and n are stale now: the caller settles N2 next, then n,
        // and each rotate_once() starts by updating its node.
        ++(same ? counts.type1 : counts.type2);
        return n2;
    };
    // One post-order pass reaches the fixpoint: a rotation at n rebuilds only n and N2 (T1, T3
    // and T4 keep their subtrees), so N2 is settled again at once, then n; every other node's
    // subtree is unchanged and stays settled. Each rotation lowers its node and raises none
    // (h(N2') <= h(N2), as h(T1) < h(T3) and h(T4) <= h(T3)), so this ends.
    auto settle_node = [&](uint32_t n, std::vector<uint32_t>& settle, RotationCounts& counts) {
        settle.assign(1, n);
        while (!settle.empty()) {
            uint32_t changed = rotate_once(settle.back(), counts);
            if (changed == kNoIndex) settle.pop_back();
            else settle.push_back(changed);
        }
    };
    // Settling a node reads and changes only its own subtree, so disjoint subtrees settle in
    // parallel, the nodes above them afterwards: the same tree as one serial post-order pass.
    // The pass is bound by cache misses on a million scattered nodes; the other core halves it.
    SubtreeCut cut = cut_below(t, 8);
    struct Local {
        RotationCounts counts;
        std::vector<uint32_t> settle;
    };
    tbb::enumerable_thread_specific<Local> locals;
    tbb::parallel_for(size_t(0), cut.subtrees.size(), [&](size_t i) {
        Local& local = locals.local();
        for (uint32_t n : post_order(t, cut.subtrees[i])) settle_node(n, local.settle, local.counts);
    });
    Local top;
    for (uint32_t n : cut.top_post_order) settle_node(n, top.settle, top.counts);
    RotationCounts counts = top.counts;
    for (const Local& l : locals) counts.type1 += l.counts.type1, counts.type2 += l.counts.type2;
    return counts;
}

}  // namespace csgray::optimizer
