// The GPU's on-device frame path, headless: primary rays made, traced and shaded on the device
// by the viewer's shader (gpu::ViewTracer over view_main.comp, built with CSG_VIEW_IMAGE), the
// background painted there too, then one read-back of the finished RGBA8 image. What
// `bench --renderer gpu` times beside the batch interface (GpuRenderer::trace, where rays go up and
// hits come back every frame). Opaque single hits only: translucent layers and `#`/`%` overlays
// (core/translucent_layers.h) and per-triangle mesh colours are the batch path's.
// No GL types in this header: the CLI includes it.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/color_scheme.h"
#include "core/flat_scene.h"
#include "core/frame.h"
#include "core/renderer.h"
#include "core/status.h"

namespace csgray {

// The read-back image: RGBA8 per pixel, R in the low byte, row 0 at the top; A is 255 where a
// surface was hit and 0 on the background.
struct DeviceImage {
    int width = 0, height = 0;
    std::vector<uint32_t> rgba;

    Rgb8 color(size_t i) const { return {uint8_t(rgba[i]), uint8_t(rgba[i] >> 8), uint8_t(rgba[i] >> 16)}; }
    bool hit(size_t i) const { return (rgba[i] >> 24) != 0; }
    double hit_fraction() const;
};

class GpuFrameTracer {
public:
    // The same refusals as GpuRenderer::create: no GL 4.3 context, a tree too deep for the GPU
    // stack, an array beyond the device's buffer limit (each naming --renderer cpu). `scene` must
    // outlive the tracer.
    static Status create(const FlatScene& scene, const RendererOptions& options, std::unique_ptr<GpuFrameTracer>& out);
    ~GpuFrameTracer();

    // One frame of `camera` at width x height into `out` (its buffer is reused). stats gets the
    // pixels as rays and the seconds from the dispatch to the end of the read-back.
    Status render(const Camera& camera, int width, int height, const Look& look, DeviceImage& out,
                  TraceStats& stats);
    // Moving objects: the top level rebuilt on the CPU and uploaded, as GpuRenderer does.
    Status set_object_transforms(std::span<const Affine> to_world);
    std::string device() const;

    struct Impl;

private:
    explicit GpuFrameTracer(const FlatScene& scene);
    const FlatScene& scene_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace csgray
