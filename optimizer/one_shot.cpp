#include "optimizer/one_shot.h"

#include <algorithm>
#include <vector>

namespace csgray::optimizer {

namespace {

// Binary height of every node as flatten() binarises it (an operation of k children is a
// left-deep chain: child 0 at depth k - 1, child j >= 1 at depth k - j), without recursion.
std::vector<uint32_t> binary_heights(const Tree& tree) {
    std::vector<uint32_t> height(tree.nodes.size(), 0);
    std::vector<std::pair<uint32_t, bool>> todo{{tree.root, false}};
    while (!todo.empty()) {
        auto [n, children_done] = todo.back();
        todo.pop_back();
        const TreeNode& node = tree.nodes[n];
        if (node.kind == NodeKind::Leaf) continue;
        if (!children_done) {
            todo.push_back({n, true});
            for (uint32_t c : node.children) todo.push_back({c, false});
            continue;
        }
        const size_t k = node.children.size();
        uint32_t h = 0;
        for (size_t j = 0; j < k; ++j) {
            uint32_t offset = uint32_t(k == 1 ? 0 : (j == 0 ? k - 1 : k - j));
            h = std::max(h, offset + height[node.children[j]]);
        }
        height[n] = h;
    }
    return height;
}

}  // namespace

OneShotDecision decide_one_shot(const Tree& tree, uint64_t pixels) {
    OneShotDecision d;
    if (tree.empty()) return d;
    const std::vector<uint32_t> height = binary_heights(tree);
    // The root union's operands: nested unions at the root are one union.
    std::vector<uint32_t> todo{tree.root};
    while (!todo.empty()) {
        uint32_t n = todo.back();
        todo.pop_back();
        const TreeNode& node = tree.nodes[n];
        if (node.kind == NodeKind::Union) {
            for (uint32_t c : node.children) todo.push_back(c);
            continue;
        }
        d.deepest_operand = std::max(d.deepest_operand, height[n]);
    }
    const uint64_t primitives = tree.primitives.size();
    if (d.deepest_operand > kDeepOperandHeight) {
        d.why = "optimized: an operand of height " + std::to_string(d.deepest_operand) + " as written";
    } else if (primitives * kPixelsPerPrimitive < pixels) {
        d.why = "optimized: " + std::to_string(primitives) + " primitives, cheap against " + std::to_string(pixels) +
                " pixels";
    } else {
        d.optimize = false;
        d.why = "not optimized: shallow as written (height " + std::to_string(d.deepest_operand) + "), " +
                std::to_string(primitives) + " primitives against " + std::to_string(pixels) +
                " pixels would cost more than one frame saves (--optimize forces it)";
    }
    return d;
}

}  // namespace csgray::optimizer
