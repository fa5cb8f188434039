// The on-device frame: gpu_renderer/viewer/shaders/view_main.comp (the shared kernel plus a main
// that makes each pixel's primary ray, traces it and shades it) dispatched one invocation per
// pixel. Shared by the viewer (viewer/csg_view_pass.h, which then draws the pixels) and the
// headless frame tracer (gpu_frame_tracer.h, which reads the image back), so both trace and shade
// with the same uniforms. Needs a current context for every call.
#pragma once
#include "core/camera.h"
#include "core/color_scheme.h"
#include "core/flat_scene.h"
#include "core/kernel.h"
#include "core/object_level.h"
#include "core/status.h"
#include "gpu_renderer/gl_buffer.h"
#include "gpu_renderer/gl_limits.h"
#include "gpu_renderer/gl_program.h"
#include "gpu_renderer/scene_buffers.h"

namespace csgray::gpu {

// What the viewer's build of the shader writes per pixel (view_main.comp's ViewPixel).
struct ViewPixel {
    kernel::vec4 color_t;  // shaded rgb, w the view depth (CSG_INF: miss)
    kernel::uvec4 info;    // x primitive (CSG_NONE: miss), y its input id
};
static_assert(sizeof(ViewPixel) == 32);

// Which build of view_main.comp the program is: the viewer's ViewPixel buffer, or the finished
// RGBA8 image with the background (CSG_VIEW_IMAGE, 4 bytes a pixel).
enum class ViewOutput { Pixels, Image };

class ViewTracer {
public:
    // Uploads the scene and picks its stack variant; on error the previous scene stays.
    // max_iterations 0: default_iteration_bound(scene).
    Status set_scene(const FlatScene& scene, const GlLimits& limits, uint32_t max_iterations = 0);
    // Moving objects: from now on pixels trace this object level (core/object_level.h).
    Status set_objects(const ObjectLevel& level, const GlLimits& limits);
    bool has_scene() const { return has_scene_; }
    uint32_t stack() const { return stack_; }  // the CSG_MAX_STACK the program must be built with
    static size_t bytes_per_pixel(ViewOutput output) { return output == ViewOutput::Image ? 4 : sizeof(ViewPixel); }

    // Traces width x height pixels with `program` (view_main.comp built for stack() and `output`)
    // into `out` (at least width * height * bytes_per_pixel bytes, bound at 6), then makes the
    // writes visible to draws and read-backs. highlight_id < 0: nothing tinted.
    void dispatch(const GlProgram& program, ViewOutput output, const Camera& camera, int width, int height,
                  const Look& look, int32_t highlight_id, const GlBuffer& out) const;

private:
    SceneBuffers scene_;
    bool has_scene_ = false;
    bool use_objects_ = false;
    uint32_t stack_ = 0;
    uint32_t max_iterations_ = 0;
    float flush_tolerance_ = 0;  // core/flush_tolerance.h of the scene set
};

}  // namespace csgray::gpu
