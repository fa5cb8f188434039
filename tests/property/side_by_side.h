// Several random trees in one scene, 12 units apart along x, so one shader build (or one BVH)
// serves them all; each tree's own bounds are kept unshifted for making its rays.
#pragma once
#include <cstdint>
#include <vector>

#include "core/flatten.h"
#include "core/renderer.h"
#include "core/tree.h"

namespace csgray::test {

// make_tree(seed) for seeds 1..count; each must fit within 12 units along x.
template <class MakeTree>
Tree side_by_side(int count, MakeTree make_tree, std::vector<Box>& bounds) {
    Tree all;
    std::vector<uint32_t> roots;
    for (int k = 0; k < count; ++k) {
        Tree t = make_tree(uint64_t(k + 1));
        const uint32_t node_base = uint32_t(all.nodes.size()), prim_base = uint32_t(all.primitives.size());
        const Affine shift = Affine::translation({12.0 * k, 0, 0});
        for (Primitive p : t.primitives) {
            p.transform = shift * p.transform;
            p.input_index += prim_base;
            all.primitives.push_back(p);
        }
        for (TreeNode n : t.nodes) {
            if (n.kind == NodeKind::Leaf) n.primitive += prim_base;
            for (uint32_t& c : n.children) c += node_base;
            all.nodes.push_back(n);
        }
        roots.push_back(t.root + node_base);
        bounds.push_back(flatten(t).bounds);
    }
    all.root = all.add_operation(NodeKind::Union, roots);
    return all;
}

// Rays for each tree of side_by_side, made for its unshifted bounds by make_rays(k, bounds[k])
// and moved along with the tree.
template <class MakeRays>
std::vector<Ray> side_by_side_rays(const std::vector<Box>& bounds, MakeRays make_rays) {
    std::vector<Ray> rays;
    for (size_t k = 0; k < bounds.size(); ++k) {
        std::vector<Ray> some = make_rays(k, bounds[k]);
        for (Ray& r : some) r.origin = r.origin + Vec3{12.0 * double(k), 0, 0};
        rays.insert(rays.end(), some.begin(), some.end());
    }
    return rays;
}

}  // namespace csgray::test
