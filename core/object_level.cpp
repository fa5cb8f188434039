#include "core/object_level.h"

#include "core/box_bvh.h"

namespace csgray {

Status check_object_transforms(const FlatScene& scene, std::span<const Affine> to_world) {
    if (scene.objects.empty() && !to_world.empty())
        return Status::error({}, "set_object_transforms: this scene was loaded without objects");
    if (to_world.size() != scene.objects.size())
        return Status::error({}, "set_object_transforms: " + std::to_string(to_world.size()) + " transforms for " +
                                     std::to_string(scene.objects.size()) + " objects");
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        const Affine& m = to_world[k];
        if (scene.objects[k].root != kNoIndex && (!m.finite() || m.determinant() == 0))
            return Status::error({}, "set_object_transforms: the transform of object " + std::to_string(k) +
                                         " is singular or not finite");
    }
    return Status::success();
}

Status build_object_level(const FlatScene& scene, std::span<const Affine> to_world, ObjectLevel& out) {
    if (Status st = check_object_transforms(scene, to_world); !st.ok) return st;
    std::vector<Box> boxes;
    std::vector<kernel::CsgObject> records;
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        if (scene.objects[k].root == kNoIndex) continue;
        const Affine& m = to_world[k];
        boxes.push_back(transformed(m, node_box(scene.nodes[scene.objects[k].root])));
        Affine inv = inverse(m);
        kernel::CsgObject o;
        for (int i = 0; i < 3; ++i)
            o.to_object[i] = {float(inv.m[i][0]), float(inv.m[i][1]), float(inv.m[i][2]), float(inv.m[i][3])};
        o.info = {scene.objects[k].root, 0, 0, 0};
        records.push_back(o);
    }
    out = {};
    if (boxes.empty()) {
        // An all-empty level: one leaf with no objects, so the walk has a root to start from.
        out.nodes.emplace_back();
        out.nodes[0].info = {1u, 0u, 0u, 0u};
        return Status::success();
    }
    BoxBvh bvh = build_box_bvh(boxes, 2);
    out.nodes = std::move(bvh.nodes);
    out.objects.reserve(records.size());
    for (uint32_t i : bvh.order) out.objects.push_back(records[i]);
    return Status::success();
}

}  // namespace csgray
