#include "core/render_frame.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/surface_color.h"

namespace csgray {

void TraceStats::merge(const TraceStats& o) {
    rays += o.rays;
    aborted += o.aborted;
    max_depth = std::max(max_depth, o.max_depth);
    max_iterations = std::max(max_iterations, o.max_iterations);
    seconds += o.seconds;
}

Status Renderer::set_object_transforms(std::span<const Affine>) {
    return Status::error({}, "the " + name() + " renderer cannot move objects (use --renderer cpu)");
}

uint32_t default_iteration_bound(const FlatScene& scene) {
    // Each node can be re-entered once per crossing of the ray with the primitives below it;
    // 64 per node plus a floor covers deep overlaps and still ends a runaway ray in milliseconds.
    uint64_t bound = (1u << 20) + 64ull * scene.nodes.size();
    return uint32_t(std::min<uint64_t>(bound, 0x7fffffffu));
}

Rgb8 preview_shade(const kernel::vec4& color, Vec3 normal, Vec3 light) {
    double len = std::sqrt(dot(normal, normal));
    double k = 0.2 + (len > 0 ? std::fabs(dot(normal, light)) / len : 0.0);
    auto channel = [&](float c) { return uint8_t(std::clamp(std::lround(255.0 * c * k), 0l, 255l)); };
    return {channel(color.x), channel(color.y), channel(color.z)};
}

Vec3 preview_light(const Camera& camera) {
    Vec3 f = normalize(camera.target - camera.eye);
    Vec3 r = normalize(cross(f, camera.up));
    Vec3 u = cross(r, f);
    return normalize(u - r - f);
}

kernel::vec4 surface_base_color(const Look& look, const kernel::CsgPrimitive& p) {
    if (look.object_colors && (p.info.z & CSG_PRIM_FLAG_COLOR)) return p.color;
    Rgb8 c = look.cut_faces && (p.info.z & CSG_PRIM_FLAG_CUT) ? look.cut : look.base;
    return {c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.f};
}

Rgb8 background_row(const Look& look, int y, int h) {
    double t = h > 1 ? double(y) / (h - 1) : 0.0;
    auto mix = [&](uint8_t a, uint8_t b) { return uint8_t(std::lround(a + (double(b) - a) * t)); };
    return {mix(look.background.r, look.background_bottom.r), mix(look.background.g, look.background_bottom.g),
            mix(look.background.b, look.background_bottom.b)};
}

Status render_frame(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                    TraceStats& stats, Frame& out, const Look& look, std::span<const OverlayPass> overlays) {
    FrameRenderer fr;
    Status st = fr.render(renderer, scene, camera, width, height, stats, look, overlays);
    out = fr.frame();
    return st;
}

Status FrameRenderer::render(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                             TraceStats& stats, const Look& look, std::span<const OverlayPass> overlays) {
    Frame& frame = frame_;
    frame.resize(width, height);
    std::vector<Ray>& rays = rays_;
    rays.resize(size_t(width) * height);
    // Rows in parallel: at 1280x720 generating and shading 0.9M rays on one core costs as much
    // as tracing a simple model on all of them.
    auto rows = tbb::blocked_range<int>(0, height, 8);
    tbb::parallel_for(rows, [&](const tbb::blocked_range<int>& r) {
        for (int y = r.begin(); y != r.end(); ++y)
            for (int x = 0; x < width; ++x) rays[size_t(y) * width + x] = camera.primary_ray(x, y, width, height);
    });
    std::vector<RayHit>& hits = hits_;
    hits.resize(rays.size());
    if (Status st = renderer.trace(rays, hits, stats); !st.ok) return st;
    const Vec3 light = preview_light(camera);
    tbb::parallel_for(rows, [&](const tbb::blocked_range<int>& r) {
        for (size_t i = size_t(r.begin()) * width; i < size_t(r.end()) * width; ++i) {
            const RayHit& h = hits[i];
            if (!h.hit()) {
                frame.color[i] = background_row(look, int(i / width), height);
                continue;
            }
            frame.depth[i] = float(h.t);  // primary directions are unit, so t is the distance
            frame.normal[i] = h.normal;
            frame.id[i] = h.id;
            frame.color[i] = preview_shade(surface_color(look, scene, h), h.normal, light);
        }
    });
    // The same light and background for the layers behind a translucent surface.
    const LayerShading shading{[&](const FlatScene& s, const RayHit& h, const Ray&) {
                                   return preview_shade(surface_color(look, s, h), h.normal, light);
                               },
                               [&](size_t pixel) { return background_row(look, int(pixel / width), height); }};
    // OpenSCAD's render draws neither `#` nor `%`.
    if (!look.modifiers) overlays = {};
    if (needs_layers(scene, overlays))
        if (Status st = composite_layers(renderer, scene, overlays, rays, hits, shading, frame, stats); !st.ok) {
            frame.resize(width, height);  // misses only, as for a failed first batch
            return st;
        }
    return Status::success();
}

}  // namespace csgray
