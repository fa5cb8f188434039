// The colour a hit surface is shaded with: the one place that picks it, so per-face colours and
// colour schemes meet here rather than in each frame loop.
#pragma once
#include "core/color_scheme.h"
#include "core/flat_scene.h"
#include "core/renderer.h"

namespace csgray {

// RGBA of the surface `h` hit (which must be a hit): a mesh triangle's own colour when its mesh
// has per-triangle colours (FlatScene::triangle_colors; a colour the user gave, as color() is)
// and the look shows object colours, else the look's choice for the primitive
// (surface_base_color: its color(), the cut colour or the base colour).
kernel::vec4 surface_color(const Look& look, const FlatScene& scene, const RayHit& h);

}  // namespace csgray
