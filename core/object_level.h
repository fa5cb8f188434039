// The top level over a scene's moving objects in the shared kernel's form: object records
// (world -> object maps, roots) and a BVH over their world boxes, rebuilt whenever they move.
// The CPU reference uses Embree for this; the GPU tracer uploads these arrays.
#pragma once
#include <span>
#include <vector>

#include "core/flat_scene.h"
#include "core/status.h"

namespace csgray {

struct ObjectLevel {
    std::vector<kernel::CsgBvhNode> nodes;  // BVH; leaves index `objects`
    std::vector<kernel::CsgObject> objects;
};

// What every renderer's set_object_transforms accepts: one finite, invertible map per
// FlatScene::objects entry (empty objects' maps are not looked at); none for a scene without objects.
Status check_object_transforms(const FlatScene& scene, std::span<const Affine> to_world);

// `to_world` has one map per FlatScene::objects entry (checked as above); empty objects are left out.
Status build_object_level(const FlatScene& scene, std::span<const Affine> to_world, ObjectLevel& out);

}  // namespace csgray
