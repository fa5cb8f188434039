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

Rgb8 shade(const kernel::vec4& color, Vec3 normal, Vec3 view_dir) {
    double lambert = std::fabs(dot(normal, view_dir));
    double k = 0.25 + 0.75 * lambert;
    auto channel = [&](float c) { return uint8_t(std::clamp(std::lround(255.0 * c * k), 0l, 255l)); };
    return {channel(color.x), channel(color.y), channel(color.z)};
}

Status render_frame(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                    TraceStats& stats, Frame& out, Background background) {
    FrameRenderer fr;
    Status st = fr.render(renderer, scene, camera, width, height, stats, background);
    out = fr.frame();
    return st;
}

Status FrameRenderer::render(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                             TraceStats& stats, Background background) {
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
    tbb::parallel_for(rows, [&](const tbb::blocked_range<int>& r) {
        for (size_t i = size_t(r.begin()) * width; i < size_t(r.end()) * width; ++i) {
            const RayHit& h = hits[i];
            if (!h.hit()) {
                frame.color[i] = background.color;
                continue;
            }
            frame.depth[i] = float(h.t);  // primary directions are unit, so t is the distance
            frame.normal[i] = h.normal;
            frame.id[i] = h.id;
            frame.color[i] = shade(surface_color(scene, h), h.normal, rays[i].direction);
        }
    });
    return Status::success();
}

}  // namespace csgray
