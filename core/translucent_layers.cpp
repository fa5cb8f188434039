#include "core/translucent_layers.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/flush_tolerance.h"

namespace csgray {

namespace {

// One translucent surface on one pixel's ray, shaded, not yet composited.
struct Layer {
    uint32_t pixel = 0;
    float t = 0;
    float r = 0, g = 0, b = 0, a = 0;
};

bool translucent(const FlatScene& scene, const RayHit& h) {
    return h.hit() && scene.primitives[h.primitive].color.w < 1.f;
}

Layer layer_at(const FlatScene& scene, const LayerShading& shading, uint32_t pixel, const Ray& ray, const RayHit& h) {
    const float alpha = scene.primitives[h.primitive].color.w;
    Rgb8 s = shading.surface(scene, h, ray);
    return {pixel, float(h.t), s.r / 255.f, s.g / 255.f, s.b / 255.f, std::clamp(alpha, 0.f, 1.f)};
}

// How far past a hit the next layer's ray starts: beyond the flush tolerance, inside which the
// kernel takes two crossings for one event (so the surface just left is not met again), and
// beyond a float tracer's rounding of t (the gpu stores t in float).
double step_past(double tol, double t) { return t + 4 * tol + 1e-6 * std::fabs(t); }

// Traces one scene's layers along the rays of `pixels` (starting with the hits `hits`, which
// are rays[k]'s), keeping those nearer than limit[pixel] (plus the step, so that a surface
// coincident with the model's is drawn over it). `all_translucent`: every surface is a layer
// (an overlay); else a hit is a layer only when its alpha is below 1 and the first opaque hit
// ends the ray, its colour and depth going to base / limit.
Status trace_layers(Renderer& renderer, const FlatScene& scene, double tol, std::vector<uint32_t> pixels,
                    std::span<const Ray> primary, std::vector<RayHit> hits, bool all_translucent,
                    std::vector<float>& limit, std::vector<Rgb8>* base, const LayerShading& shading,
                    std::vector<Layer>& out, TraceStats& stats) {
    std::vector<Ray> rays;
    for (int layer = 0; !pixels.empty(); ++layer) {
        std::vector<uint32_t> next;
        rays.clear();
        for (size_t k = 0; k < pixels.size(); ++k) {
            const uint32_t p = pixels[k];
            const RayHit& h = hits[k];
            const Ray& ray = primary[p];
            const bool is_layer = h.hit() && (all_translucent || translucent(scene, h));
            if (!all_translucent && !is_layer) {
                // The opaque surface behind the layers, or the background: what they lie over.
                (*base)[p] = h.hit() ? shading.surface(scene, h, ray) : shading.background(p);
                limit[p] = h.hit() ? float(h.t) : INFINITY;
                continue;
            }
            if (!is_layer || h.t > step_past(tol, limit[p])) continue;
            if (layer >= kMaxTranslucentLayers) {
                if (!all_translucent) (*base)[p] = shading.background(p), limit[p] = INFINITY;
                continue;
            }
            out.push_back(layer_at(scene, shading, p, ray, h));
            if (scene.primitives[h.primitive].color.w >= 1.f) continue;  // an opaque overlay surface
            next.push_back(p);
            rays.push_back({ray.origin, ray.direction, step_past(tol, h.t)});
        }
        pixels = std::move(next);
        if (pixels.empty()) break;
        hits.assign(rays.size(), RayHit{});
        if (Status st = renderer.trace(rays, hits, stats); !st.ok) return st;
    }
    return Status::success();
}

}  // namespace

bool needs_layers(const FlatScene& scene, std::span<const OverlayPass> overlays) {
    for (const OverlayPass& o : overlays)
        if (o.renderer && o.scene && !o.scene->empty()) return true;
    return std::any_of(scene.primitives.begin(), scene.primitives.end(),
                       [](const kernel::CsgPrimitive& p) { return p.color.w < 1.f; });
}

Status composite_layers(Renderer& renderer, const FlatScene& scene, std::span<const OverlayPass> overlays,
                        std::span<const Ray> primary, std::span<const RayHit> first, const LayerShading& shading,
                        Frame& frame, TraceStats& stats) {
    const size_t n = primary.size();
    std::vector<float> limit(n);
    std::vector<Rgb8> base = frame.color;
    std::vector<Layer> layers;
    double tol = flush_tolerance(scene);
    for (const OverlayPass& o : overlays)
        if (o.scene) tol = std::max(tol, flush_tolerance(*o.scene));

    // The model: its own translucent surfaces, and the opaque one behind them.
    std::vector<uint32_t> pixels;
    std::vector<RayHit> hits;
    for (size_t i = 0; i < n; ++i) {
        limit[i] = first[i].hit() ? float(first[i].t) : INFINITY;
        if (!translucent(scene, first[i])) continue;
        limit[i] = INFINITY;  // until the opaque surface behind is found
        pixels.push_back(uint32_t(i));
        hits.push_back(first[i]);
    }
    const bool model_layers = !pixels.empty();
    if (model_layers)
        if (Status st = trace_layers(renderer, scene, tol, std::move(pixels), primary, std::move(hits), false, limit,
                                     &base, shading, layers, stats);
            !st.ok)
            return st;

    // Each overlay, in front of the model's opaque surface.
    for (const OverlayPass& o : overlays) {
        if (!o.renderer || !o.scene || o.scene->empty()) continue;
        std::vector<RayHit> oh(n);
        if (Status st = o.renderer->trace(primary, oh, stats); !st.ok) return st;
        std::vector<uint32_t> op;
        std::vector<RayHit> ohits;
        for (size_t i = 0; i < n; ++i)
            if (oh[i].hit()) op.push_back(uint32_t(i)), ohits.push_back(oh[i]);
        if (Status st = trace_layers(*o.renderer, *o.scene, tol, std::move(op), primary, std::move(ohits), true, limit,
                                     nullptr, shading, layers, stats);
            !st.ok)
            return st;
    }
    if (layers.empty() && !model_layers) return Status::success();

    // Per pixel, nearest first (stable: coincident surfaces keep the model-then-overlay order).
    std::vector<uint32_t> start(n + 1, 0);
    for (const Layer& l : layers) ++start[l.pixel + 1];
    for (size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<Layer> sorted(layers.size());
    {
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (const Layer& l : layers) sorted[fill[l.pixel]++] = l;
    }
    tbb::parallel_for(size_t(0), n, [&](size_t i) {
        if (start[i] == start[i + 1]) {
            frame.color[i] = base[i];
            return;
        }
        auto b = sorted.begin() + start[i], e = sorted.begin() + start[i + 1];
        std::stable_sort(b, e, [](const Layer& x, const Layer& y) { return x.t < y.t; });
        float r = 0, g = 0, bl = 0, transmitted = 1;
        for (auto it = b; it != e && transmitted > 0; ++it) {
            float w = transmitted * it->a;
            r += w * it->r, g += w * it->g, bl += w * it->b;
            transmitted *= 1 - it->a;
        }
        const Rgb8 under = base[i];
        auto channel = [](float v) { return uint8_t(std::clamp(std::lround(255.f * v), 0l, 255l)); };
        frame.color[i] = {channel(r + transmitted * under.r / 255.f), channel(g + transmitted * under.g / 255.f),
                          channel(bl + transmitted * under.b / 255.f)};
    });
    return Status::success();
}

}  // namespace csgray
