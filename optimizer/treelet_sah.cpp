#include "optimizer/treelet_sah.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for_each.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <limits>

namespace csgray::optimizer {

namespace {

constexpr int kBins = 16;
constexpr float kInfinityF = std::numeric_limits<float>::infinity();
// Ranges at least this large on both sides of a split are built as parallel tasks; below it a
// task costs more than it saves.
constexpr uint32_t kParallelGrain = 4096;
// From this many operands on, a split bins one axis instead of three (see split()).
constexpr uint32_t kSingleAxisCount = 4096;
// Up to this many operands a split sorts them and evaluates every split plane (split_small()).
constexpr uint32_t kSmallCount = 16;

// A treelet operand: a subtree whose root is not the treelet's operation. Floats, 32 bytes:
// splitting a million-operand treelet streams this array once per level, and that memory
// traffic, not the arithmetic, is what the build costs; the SAH is a heuristic, so float
// precision changes no result that matters (the tree's sets never depend on it).
struct Operand {
    float lo[3], hi[3];  // proxy bounds for the SAH (below)
    float weight;        // primitives below it: what a ray that enters its box may have to visit
    uint32_t node;
    float centroid(int axis) const { return 0.5f * (lo[axis] + hi[axis]); }
};

Operand make_operand(uint32_t node, const Box& b, double weight) {
    return {{float(b.min.x), float(b.min.y), float(b.min.z)}, {float(b.max.x), float(b.max.y), float(b.max.z)},
            float(weight), node};
}

// Bin bounds in float, empty as +inf/-inf.
struct BinBox {
    float lo[3] = {kInfinityF, kInfinityF, kInfinityF}, hi[3] = {-kInfinityF, -kInfinityF, -kInfinityF};
    void add(const float* l, const float* h) {
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], l[a]), hi[a] = std::max(hi[a], h[a]);
    }
    double area() const {
        if (lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]) return 0.0;
        double x = double(hi[0]) - lo[0], y = double(hi[1]) - lo[1], z = double(hi[2]) - lo[2];
        return 2 * (x * y + y * z + z * x);
    }
};

// Proxy bounds: the paper builds the treelet BVH over bounds "precomputed for the input tree in
// general form", and negated leaves keep their original bounds (a complement's true bounds are
// infinite and say nothing about where the primitive is). So: leaves their own box, operations
// the merge of their children's proxies.
void compute_proxies(const PositiveTree& t, std::vector<Box>& proxy, std::vector<double>& leaves) {
    proxy.assign(t.nodes.size(), Box{});
    leaves.assign(t.nodes.size(), 0);
    auto visit = [&](uint32_t n) {
        const PositiveNode& p = t.nodes[n];
        if (p.kind == NodeKind::Leaf) {
            proxy[n] = p.box;
            leaves[n] = 1;
        } else {
            proxy[n] = merge(proxy[p.left], proxy[p.right]);
            leaves[n] = leaves[p.left] + leaves[p.right];
        }
    };
    // to_positive numbers nodes in pre-order, so a reverse index sweep visits children before
    // parents without building a post-order list of millions of nodes; any other numbering
    // takes the general walk.
    bool pre_order = true;
    for (uint32_t n = 0; n < t.nodes.size() && pre_order; ++n)
        if (t.nodes[n].kind != NodeKind::Leaf) pre_order = t.nodes[n].left > n && t.nodes[n].right > n;
    if (pre_order) {
        for (uint32_t n = uint32_t(t.nodes.size()); n-- > 0;) visit(n);
    } else {
        for (uint32_t n : post_order(t)) visit(n);
    }
}

// Exact SAH split of a small range: sort by centroid along each axis and try every position.
// A binned split costs a fixed few hundred nanoseconds (clearing and sweeping 3 x 16 bins)
// however few operands it has, and a million-operand treelet makes about a million splits, most
// of them small: with binning everywhere that fixed cost was most of the optimizer's SAH time.
// Below kBins operands the exact sweep is also the better tree.
uint32_t split_small(Operand* ops, uint32_t count) {
    auto by_centroid = [](int axis) {
        // Ties broken by node so the order, and the tree, never depends on the input's order.
        return [axis](const Operand& a, const Operand& b) {
            float ca = a.centroid(axis), cb = b.centroid(axis);
            return ca < cb || (ca == cb && a.node < b.node);
        };
    };
    std::array<double, kSmallCount> right_area{}, right_weight{};
    double best_cost = kInfinity;
    int best_axis = 0;
    uint32_t best_left = count / 2;
    for (int axis = 0; axis < 3; ++axis) {
        std::sort(ops, ops + count, by_centroid(axis));
        BinBox acc;
        double w = 0;
        for (uint32_t i = count - 1; i > 0; --i) {
            acc.add(ops[i].lo, ops[i].hi);
            w += ops[i].weight;
            right_area[i] = acc.area();
            right_weight[i] = w;
        }
        acc = BinBox{};
        w = 0;
        for (uint32_t i = 0; i + 1 < count; ++i) {
            acc.add(ops[i].lo, ops[i].hi);
            w += ops[i].weight;
            double cost = acc.area() * w + right_area[i + 1] * right_weight[i + 1];
            if (cost < best_cost) best_cost = cost, best_axis = axis, best_left = i + 1;
        }
    }
    if (best_axis != 2) std::sort(ops, ops + count, by_centroid(best_axis));
    return best_left;
}

// Binned SAH split of ops[0, count): reorders the range and returns the size of its left part.
// The cost is the one single-hit CSG pays: a ray that misses a node's box skips the whole
// subtree (the traversal tests every node's box), so a child costs its box's chance of being hit
// given its parent's (surface area ratio) times the primitives below it. That is the BVH SAH,
// because the Cameron bounds of a union are the merge of its children's, and for intersections
// the merged proxy is the bound that reorders operands without changing the result.
uint32_t split(Operand* ops, uint32_t count) {
    if (count <= kSmallCount) return split_small(ops, count);
    float cmin[3] = {kInfinityF, kInfinityF, kInfinityF}, cmax[3] = {-kInfinityF, -kInfinityF, -kInfinityF};
    for (uint32_t i = 0; i < count; ++i)
        for (int a = 0; a < 3; ++a) {
            float c = ops[i].centroid(a);
            cmin[a] = std::min(cmin[a], c), cmax[a] = std::max(cmax[a], c);
        }
    float extent[3];
    for (int a = 0; a < 3; ++a) extent[a] = std::max(0.0f, cmax[a] - cmin[a]);
    double best_cost = kInfinity;
    int best_axis = -1, best_split = 0;
    // Large ranges are binned on the centroids' longest axis only (Wald 2007's choice), a third
    // of the binning at the top levels of a million-operand treelet, where the other axes
    // rarely win (Satellites (b): SAH cost 151.50 -> 151.55). Smaller ones try all three.
    int first_axis = 0, last_axis = 2;
    if (count >= kSingleAxisCount) {
        first_axis = extent[0] >= extent[1] && extent[0] >= extent[2] ? 0 : extent[1] >= extent[2] ? 1 : 2;
        last_axis = first_axis;
    }
    std::array<std::array<BinBox, kBins>, 3> bin_box{};
    std::array<std::array<double, kBins>, 3> bin_weight{};
    float scale[3];
    for (int axis = 0; axis < 3; ++axis) scale[axis] = extent[axis] > 0 ? kBins / extent[axis] : 0.0f;
    auto bin_of = [&](const Operand& o, int axis) {
        return std::clamp(int((o.centroid(axis) - cmin[axis]) * scale[axis]), 0, kBins - 1);
    };
    for (uint32_t i = 0; i < count; ++i) {
        const Operand& o = ops[i];
        for (int axis = first_axis; axis <= last_axis; ++axis) {
            int b = bin_of(o, axis);
            bin_box[axis][b].add(o.lo, o.hi);
            bin_weight[axis][b] += o.weight;
        }
    }
    for (int axis = first_axis; axis <= last_axis; ++axis) {
        if (extent[axis] <= 0) continue;
        // Sweep: right-side areas and weights, then left side against them.
        std::array<double, kBins> right_area{}, right_weight{};
        BinBox acc;
        double w = 0;
        for (int b = kBins - 1; b > 0; --b) {
            acc.add(bin_box[axis][b].lo, bin_box[axis][b].hi);
            w += bin_weight[axis][b];
            right_area[b] = acc.area();
            right_weight[b] = w;
        }
        acc = BinBox{};
        w = 0;
        for (int b = 0; b < kBins - 1; ++b) {
            acc.add(bin_box[axis][b].lo, bin_box[axis][b].hi);
            w += bin_weight[axis][b];
            if (w == 0 || right_weight[b + 1] == 0) continue;
            double cost = acc.area() * w + right_area[b + 1] * right_weight[b + 1];
            if (cost < best_cost) best_cost = cost, best_axis = axis, best_split = b;
        }
    }
    if (best_axis < 0) return count / 2;  // all centroids coincide: any balanced split
    Operand* it = std::partition(ops, ops + count, [&](const Operand& o) { return bin_of(o, best_axis) <= best_split; });
    uint32_t left = uint32_t(it - ops);
    return left == 0 || left == count ? count / 2 : left;
}

// Builds a binary tree of operation `op` over ops[0, count) into the inner nodes slots[0,
// count - 1), slots[0] becoming its root. A range's left part takes the slots right after its
// own and its right part the rest, so every node's index follows from the splits alone: the
// tree is the same whichever thread builds which part.
void build(PositiveTree& t, NodeKind op, Operand* ops, uint32_t count, const uint32_t* slots) {
    struct Task {
        Operand* ops;
        uint32_t count;
        const uint32_t* slots;
    };
    std::vector<Task> todo{{ops, count, slots}};
    while (!todo.empty()) {
        Task task = todo.back();
        todo.pop_back();
        if (task.count < 2) continue;
        // Two operands make the same node whichever way they are split.
        uint32_t lc = task.count == 2 ? 1 : split(task.ops, task.count), rc = task.count - lc;
        PositiveNode& n = t.nodes[task.slots[0]];
        n.kind = op;
        n.left = lc == 1 ? task.ops[0].node : task.slots[1];
        n.right = rc == 1 ? task.ops[lc].node : task.slots[lc];
        Task left{task.ops, lc, task.slots + 1}, right{task.ops + lc, rc, task.slots + lc};
        if (lc >= kParallelGrain && rc >= kParallelGrain) {
            // Both halves are large: the other core may take one (recursion depth is at most
            // log2(count / kParallelGrain), since each level at least halves the smaller side).
            tbb::parallel_invoke([&] { build(t, op, left.ops, left.count, left.slots); },
                                 [&] { build(t, op, right.ops, right.count, right.slots); });
        } else {
            todo.push_back(right);
            todo.push_back(left);
        }
    }
}

struct Scratch {
    std::vector<Operand> ops;
    std::vector<uint32_t> inner, expand;
};

}  // namespace

void rebuild_treelets(PositiveTree& t, std::vector<Box>& proxy) {
    if (t.root == kNoIndex) return;
    std::vector<double> leaves;
    compute_proxies(t, proxy, leaves);
    tbb::enumerable_thread_specific<Scratch> scratch;
    // A treelet's rebuild reuses its own inner nodes (a binary treelet over k operands has k - 1
    // of them, the root staying where it was), so no node moves, nothing is appended, parents'
    // links stay valid, and treelets are disjoint: each operand's treelet is rebuilt as its own
    // parallel task, and what it becomes depends only on its own subtree.
    auto rebuild = [&](uint32_t root, tbb::feeder<uint32_t>& feeder) {
        // Moved out, not referenced: while build() waits in parallel_invoke this thread may run
        // another treelet's task, which then takes an empty buffer instead of clobbering ours.
        Scratch s = std::move(scratch.local());
        const NodeKind op = t.nodes[root].kind;
        s.ops.clear();
        s.inner.clear();
        s.expand.assign(1, root);
        // Collect the treelet's operands: descend through nodes of the same operation.
        while (!s.expand.empty()) {
            uint32_t n = s.expand.back();
            s.expand.pop_back();
            const PositiveNode& p = t.nodes[n];
            // An object root inside the treelet is an operand: its subtree stays whole.
            if (p.kind == op && (n == root || p.object < 0)) {
                s.inner.push_back(n);
                s.expand.push_back(p.right);
                s.expand.push_back(p.left);
            } else {
                s.ops.push_back(make_operand(n, proxy[n], leaves[n]));
            }
        }
        build(t, op, s.ops.data(), uint32_t(s.ops.size()), s.inner.data());
        // Continue with the treelet's outer nodes: each operand roots a treelet of its own.
        for (const Operand& o : s.ops)
            if (t.nodes[o.node].kind != NodeKind::Leaf) feeder.add(o.node);
        scratch.local() = std::move(s);
    };
    if (t.nodes[t.root].kind == NodeKind::Leaf) return;
    uint32_t first[1] = {t.root};
    tbb::parallel_for_each(first, first + 1, rebuild);
}

}  // namespace csgray::optimizer
