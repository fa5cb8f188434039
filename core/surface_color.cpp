#include "core/surface_color.h"

#include "core/render_frame.h"

namespace csgray {

kernel::vec4 surface_color(const Look& look, const FlatScene& scene, const RayHit& h) {
    if (look.object_colors && h.face != kNoIndex && h.primitive < scene.triangle_colors_first.size()) {
        uint32_t first = scene.triangle_colors_first[h.primitive];
        // The primitive's count bounds the face; a stale or foreign index falls back to the primitive.
        if (first != kNoIndex && h.face < scene.primitives[h.primitive].shape.z &&
            size_t(first) + h.face < scene.triangle_colors.size())
            return scene.triangle_colors[first + h.face];
    }
    return surface_base_color(look, scene.primitives[h.primitive]);
}

}  // namespace csgray
