#include "optimizer/optimize.h"

#include <algorithm>
#include <chrono>

#include "core/flatten.h"
#include "optimizer/height.h"
#include "optimizer/positive_form.h"
#include "optimizer/treelet_sah.h"

namespace csgray::optimizer {

double sah_cost(const FlatScene& scene) {
    if (scene.empty()) return 0;
    auto area = [](const kernel::CsgNode& n) {
        double x = n.box_max.x - n.box_min.x, y = n.box_max.y - n.box_min.y, z = n.box_max.z - n.box_min.z;
        return 2 * (x * y + y * z + z * x);
    };
    double root = area(scene.nodes[0]);
    if (root <= 0) return double(scene.nodes.size());
    double sum = 0;
    for (const auto& n : scene.nodes) sum += area(n) / root;
    return sum;
}

namespace {

// Height and SAH cost of a binary tree from its own boxes, without laying it out.
void describe(const BinaryTree& bin, uint32_t& height, uint64_t& nodes, double& sah) {
    height = 0, nodes = 0, sah = 0;
    if (bin.root == kNoIndex) return;
    double root_area = bin.nodes[bin.root].box.surface_area();
    std::vector<std::pair<uint32_t, uint32_t>> stack{{bin.root, 0}};
    while (!stack.empty()) {
        auto [n, depth] = stack.back();
        stack.pop_back();
        const BinaryNode& b = bin.nodes[n];
        ++nodes;
        sah += root_area > 0 ? b.box.surface_area() / root_area : 1.0;
        if (b.kind == NodeKind::Leaf) {
            height = std::max(height, depth);
        } else {
            stack.push_back({b.left, depth + 1});
            stack.push_back({b.right, depth + 1});
        }
    }
}

}  // namespace

FlatScene optimize(const Tree& tree, OptimizeReport* report, const FlattenOptions& options,
                   const OptimizeOptions& optimize_options) {
    auto start = std::chrono::steady_clock::now();
    // Memory is reused along the pipeline rather than freed and allocated again: for a million
    // primitives each array is a hundred MB or more, and faulting in fresh pages costs more
    // than the work on them (a third of the time in a profile on the shared 2-core machine).
    // The input's node buffer becomes the general form's, the proxies' the rotations' bounds.
    BinaryTree general = binarize(tree, options);
    // The "before" figures are the report's, not the optimizer's work: kept out of its time.
    auto describe_start = std::chrono::steady_clock::now();
    if (report) describe(general, report->height_before, report->nodes_before, report->sah_before);
    start += std::chrono::steady_clock::now() - describe_start;
    PositiveTree positive = to_positive(general);
    std::vector<Box> scratch;
    rebuild_treelets(positive, scratch);
    RotationCounts rotations = minimize_height(positive, optimize_options.type2_rotations, scratch);
    scratch = {};
    bool ok = to_general(positive, general);
    positive = {};
    // A bounded input cannot come back as a complement; if it ever did, the input is safe.
    if (!ok) {
        general = binarize(tree, options);
        if (report) {
            report->fell_back = true;
            report->why = "the optimized tree came back as a complement (unbounded); the unoptimized tree is used";
        }
    }
    FlatScene out = layout(tree, general);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (report) {
        report->height_after = out.height;
        report->nodes_after = out.nodes.size();
        report->sah_after = sah_cost(out);
        report->rotations = rotations.type1 + rotations.type2;
        report->rotations_type2 = rotations.type2;
        report->seconds = seconds;
    }
    return out;
}

}  // namespace csgray::optimizer
