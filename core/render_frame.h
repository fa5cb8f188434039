// Frames on top of Renderer::trace: primary rays, one batch, OpenSCAD's preview lighting.
#pragma once
#include <vector>

#include "core/camera.h"
#include "core/color_scheme.h"
#include "core/flat_scene.h"
#include "core/frame.h"
#include "core/renderer.h"
#include "core/translucent_layers.h"

namespace csgray {

// Renders frames into buffers it keeps: at 1280x720 a frame's rays, hits and AOVs are ~130 MB,
// and faulting fresh pages in every frame costs more than tracing a simple model.
class FrameRenderer {
public:
    // `band_rays` > 0: trace at most about that many rays per Renderer::trace call, a band of whole
    // rows at a time, so the ray and hit buffers stay that small (frames with translucent layers
    // or overlays still go in one batch: compositing needs all of them). 0: one batch a frame.
    explicit FrameRenderer(size_t band_rays = 0) : band_rays_(band_rays) {}

    // On failure the frame holds misses only; frame() stays valid until the next render().
    // Translucent primitives and `overlays` are composited over the single hit (translucent_layers.h).
    Status render(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                  TraceStats& stats, const Look& look = {}, std::span<const OverlayPass> overlays = {});
    const Frame& frame() const { return frame_; }
    // Hands the frame over (render_frame's one-shot callers): a 1280x720 frame is 32 MB to copy.
    Frame take_frame() { return std::move(frame_); }

private:
    size_t band_rays_ = 0;
    std::vector<Ray> rays_;
    std::vector<RayHit> hits_;
    Frame frame_;
};

// Camera::primary_ray for every pixel of one frame, with what does not depend on the pixel (the
// basis, tan(fov/2), f + x r per column, y u per row) computed once: the same operations in the
// same order on the same values, so the same bits (PrimaryRays tests check every pixel against
// primary_ray), at a fraction of its cost (it was a quarter of City (a)'s frame: bench/README).
class PrimaryRays {
public:
    PrimaryRays(const Camera& camera, int width, int height);
    Ray operator()(int px, int py) const {
        if (ortho_) return Ray{eye_ + distance_ * (xr_[px] + yu_[py]) - backoff_f_, f_, 0.0};
        return Ray{eye_, normalize(fxr_[px] + yu_[py]), 0.0};
    }

private:
    bool ortho_ = false;
    Vec3 eye_, f_, backoff_f_;
    double distance_ = 0;
    std::vector<Vec3> xr_, fxr_, yu_;  // x r and f + x r per column, y u per row
};

// One frame, for callers that render once.
Status render_frame(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                    TraceStats& stats, Frame& out, const Look& look = {}, std::span<const OverlayPass> overlays = {});

// OpenSCAD's preview lighting (GLView::initializeGL): two opposite directional lights fixed to
// the camera, from eye-space (-1,-1,1) and (1,1,-1) in its modelview frame (x right, y into the
// screen, z up), diffuse 1, the default 0.2 ambient, colour as material: c * (0.2 + |n.l|),
// clamped. `light` is that direction in world space (preview_light).
Rgb8 preview_shade(const kernel::vec4& color, Vec3 normal, Vec3 light);
Vec3 preview_light(const Camera& camera);

// The colour a surface of `p` is painted before lighting: its color() when given (also on a
// subtracted object, as OpenSCAD's preview shows it), else the look's cut colour on a cut face,
// else the look's base colour.
kernel::vec4 surface_base_color(const Look& look, const kernel::CsgPrimitive& p);

// The background of row y of an h-row frame (a vertical gradient, or one colour).
Rgb8 background_row(const Look& look, int y, int h);

}  // namespace csgray
