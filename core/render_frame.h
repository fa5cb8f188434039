// Frames on top of Renderer::trace: primary rays, one batch, headlight shading.
#pragma once
#include "core/camera.h"
#include "core/flat_scene.h"
#include "core/frame.h"
#include "core/renderer.h"
#include "core/translucent_layers.h"

namespace csgray {

struct Background {
    Rgb8 color{255, 255, 229};  // OpenSCAD's "Cornfield" background
};

// Renders frames into buffers it keeps: at 1280x720 a frame's rays, hits and AOVs are ~130 MB,
// and faulting fresh pages in every frame costs more than tracing a simple model.
class FrameRenderer {
public:
    // On failure the frame holds misses only; frame() stays valid until the next render().
    // Translucent primitives and `overlays` are composited over the single hit (translucent_layers.h).
    Status render(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                  TraceStats& stats, Background background = {}, std::span<const OverlayPass> overlays = {});
    const Frame& frame() const { return frame_; }

private:
    std::vector<Ray> rays_;
    std::vector<RayHit> hits_;
    Frame frame_;
};

// One frame, for callers that render once.
Status render_frame(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                    TraceStats& stats, Frame& out, Background background = {},
                    std::span<const OverlayPass> overlays = {});

// Headlight Lambert: the light sits at the eye, so |cos| between the normal and the view ray.
Rgb8 shade(const kernel::vec4& color, Vec3 normal, Vec3 view_dir);

}  // namespace csgray
