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

namespace {

// clamp(lround(v), 0, 255) without the libm call: v - trunc(v) is exact below 2^52, so the
// half-away-from-zero decision is lround's. NaN, negatives and values past long's range (+inf
// included: glibc's lround gives LONG_MIN there on x86-64) clamp to 0 as they did.
uint8_t round_channel(double v) {
    if (!(v > 0) || v >= 0x1p63) return 0;
    if (v >= 255) return 255;
    int i = int(v);
    return uint8_t(i + (v - i >= 0.5));
}

}  // namespace

Rgb8 preview_shade(const kernel::vec4& color, Vec3 normal, Vec3 light) {
    double len = std::sqrt(dot(normal, normal));
    double k = 0.2 + (len > 0 ? std::fabs(dot(normal, light)) / len : 0.0);
    auto channel = [&](float c) { return round_channel(255.0 * c * k); };
    return {channel(color.x), channel(color.y), channel(color.z)};
}

Vec3 preview_light(const Camera& camera) {
    const CameraBasis b = camera.basis();
    return normalize(b.u - b.r - b.f);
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

PrimaryRays::PrimaryRays(const Camera& camera, int width, int height)
    : ortho_(camera.projection == Projection::Orthographic), eye_(camera.eye) {
    // Camera::primary_ray's expressions, split where they stop depending on the pixel.
    const auto [f, r, u, th, a] = camera.basis(width, height);
    f_ = f;
    distance_ = camera.distance();
    backoff_f_ = camera.ortho_backoff() * f_;
    xr_.resize(size_t(std::max(width, 0)));
    fxr_.resize(xr_.size());
    yu_.resize(size_t(std::max(height, 0)));
    for (int px = 0; px < width; ++px) {
        double x = (2.0 * (px + 0.5) / width - 1.0) * th * a;
        xr_[px] = x * r;
        fxr_[px] = f_ + xr_[px];
    }
    for (int py = 0; py < height; ++py) {
        double y = (1.0 - 2.0 * (py + 0.5) / height) * th;
        yu_[py] = y * u;
    }
}

Status render_frame(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                    TraceStats& stats, Frame& out, const Look& look, std::span<const OverlayPass> overlays) {
    // One frame: buffers for the whole frame's rays and hits (96 MB at 1280x720) would be faulted
    // in for a single use, about 0.1 s of system time a process; bands of 2^17 rays (13 MB) are
    // reused instead (bench/README, "Issue 22 point 2: levers").
    FrameRenderer fr(size_t(1) << 17);
    Status st = fr.render(renderer, scene, camera, width, height, stats, look, overlays);
    out = fr.take_frame();
    return st;
}

Status FrameRenderer::render(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                             TraceStats& stats, const Look& look, std::span<const OverlayPass> overlays) {
    Frame& frame = frame_;
    const size_t n = size_t(width) * height;
    // The shading pass below writes every pixel of every AOV, so only the sizes are set here
    // (Frame::resize's fill of 32 MB would be written over).
    frame.width = width, frame.height = height;
    frame.color.resize(n), frame.depth.resize(n), frame.normal.resize(n), frame.id.resize(n);
    // OpenSCAD's render draws neither `#` nor `%`.
    if (!look.modifiers) overlays = {};
    const bool layers = needs_layers(scene, overlays);
    int band = height;
    if (!layers && band_rays_ > 0) band = int(std::clamp<size_t>(band_rays_ / size_t(std::max(width, 1)), 1, size_t(std::max(height, 1))));
    std::vector<Ray>& rays = rays_;
    std::vector<RayHit>& hits = hits_;
    if (n == 0) rays.clear(), hits.clear();  // no band runs; compositing must not see the last frame's
    const PrimaryRays primary(camera, width, height);
    const Vec3 light = preview_light(camera);
    for (int y0 = 0; y0 < height; y0 += band) {
        const int y1 = std::min(height, y0 + band);
        const size_t first = size_t(y0) * width, count = size_t(y1 - y0) * width;
        rays.resize(count);
        hits.resize(count);
        // Rows in parallel: at 1280x720 generating and shading 0.9M rays on one core costs as much
        // as tracing a simple model on all of them. Row order, not tiles: 16x16 and 4x4 tiles were
        // no faster (bench/README, "Issue 22 point 2: levers").
        auto rows = tbb::blocked_range<int>(y0, y1, 8);
        tbb::parallel_for(rows, [&](const tbb::blocked_range<int>& r) {
            for (int y = r.begin(); y != r.end(); ++y)
                for (int x = 0; x < width; ++x) rays[size_t(y) * width + x - first] = primary(x, y);
        });
        if (Status st = renderer.trace(rays, hits, stats); !st.ok) {
            frame.resize(width, height);  // misses only
            return st;
        }
        tbb::parallel_for(rows, [&](const tbb::blocked_range<int>& r) {
            for (int y = r.begin(); y != r.end(); ++y) {
                const Rgb8 background = background_row(look, y, height);
                for (size_t i = size_t(y) * width, end = i + width; i < end; ++i) {
                    const RayHit& h = hits[i - first];
                    if (!h.hit()) {
                        frame.color[i] = background;
                        frame.depth[i] = INFINITY;
                        frame.normal[i] = {};
                        frame.id[i] = -1;
                        continue;
                    }
                    frame.depth[i] = float(h.t);  // primary directions are unit, so t is the distance
                    frame.normal[i] = h.normal;
                    frame.id[i] = h.id;
                    frame.color[i] = preview_shade(surface_color(look, scene, h), h.normal, light);
                }
            }
        });
    }
    // The same light and background for the layers behind a translucent surface.
    const LayerShading shading{[&](const FlatScene& s, const RayHit& h, const Ray&) {
                                   return preview_shade(surface_color(look, s, h), h.normal, light);
                               },
                               [&](size_t pixel) { return background_row(look, int(pixel / width), height); }};
    if (layers)
        if (Status st = composite_layers(renderer, scene, overlays, rays, hits, shading, frame, stats); !st.ok) {
            frame.resize(width, height);  // misses only, as for a failed first batch
            return st;
        }
    return Status::success();
}

}  // namespace csgray
