// Translucency on top of Renderer::trace, at the frame level, so every backend that answers
// batches of rays (cpu, gpu, oracle) draws it the same way: where a ray's hit is translucent
// (a colour's alpha < 1, or any surface of an overlay scene), the ray goes on from just past it,
// a bounded number of times, and the surfaces are composited front to back with the over
// operator onto the first opaque surface behind them (docs/translucency.md).
#pragma once
#include <functional>
#include <span>

#include "core/flat_scene.h"
#include "core/frame.h"
#include "core/renderer.h"

namespace csgray {

// A scene drawn in the preview only (OpenSCAD's `#` and `%`, core/overlay_tree.h), traced by a
// renderer of its own. Its surfaces are layers like the model's translucent ones, hidden by the
// model's opaque surface in front of them (a depth test) and drawn over one they coincide with.
struct OverlayPass {
    Renderer* renderer = nullptr;
    const FlatScene* scene = nullptr;
};

// Translucent surfaces one ray passes through, per scene (the model, each overlay): a ray still
// inside translucent surfaces after this many ends there, and the background shows through the
// rest. 8 covers a translucent part seen through another one (4 faces) twice over.
inline constexpr int kMaxTranslucentLayers = 8;

// Whether the frame needs more than the single hit: a translucent primitive in the model, or an
// overlay. When false the frame is exactly the single-hit frame.
bool needs_layers(const FlatScene& scene, std::span<const OverlayPass> overlays);

// How the frame's single-hit pass colours a surface and a miss, so that layers are lit as
// the opaque surfaces are (a layer's alpha is its primitive's colour's).
struct LayerShading {
    // The lit colour of hit `h` of `ray` on `scene` (the model's or an overlay's).
    std::function<Rgb8(const FlatScene& scene, const RayHit& h, const Ray& ray)> surface;
    std::function<Rgb8(size_t pixel)> background;  // what a miss shows
};

// Recolours `frame` from the model's first hits `first` of `primary` (frame.color already holds
// their single-hit shading, which stays wherever no layer is): only colours change; depth,
// normal and id stay the model's first hit, as compare and the AOVs want.
Status composite_layers(Renderer& renderer, const FlatScene& scene, std::span<const OverlayPass> overlays,
                        std::span<const Ray> primary, std::span<const RayHit> first, const LayerShading& shading,
                        Frame& frame, TraceStats& stats);

}  // namespace csgray
