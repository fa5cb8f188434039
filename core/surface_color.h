// The colour a hit surface is shaded with: the one place that picks it, so per-face colours and
// colour schemes meet here rather than in each frame loop.
#pragma once
#include "core/flat_scene.h"
#include "core/renderer.h"

namespace csgray {

// RGBA of the surface `h` hit (which must be a hit): a mesh triangle's own colour when its mesh
// has per-triangle colours (FlatScene::triangle_colors), else the primitive's colour.
kernel::vec4 surface_color(const FlatScene& scene, const RayHit& h);

}  // namespace csgray
