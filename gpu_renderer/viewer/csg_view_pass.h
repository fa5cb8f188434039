// The traced part of a viewer frame: the shared kernel as a compute shader writing one shaded
// pixel (color, depth, primitive) per invocation into a storage buffer (gpu::ViewTracer, the
// on-device path `bench --renderer gpu` times too), then a fullscreen pass that shows it and
// writes gl_FragDepth, so rasterized geometry drawn after it is occluded by the CSG surface.
// Needs the window's context current for every call.
#pragma once
#include <map>

#include "core/camera.h"
#include "core/color_scheme.h"
#include "core/flat_scene.h"
#include "core/object_level.h"
#include "core/status.h"
#include "gpu_renderer/gl_buffer.h"
#include "gpu_renderer/gl_limits.h"
#include "gpu_renderer/gl_program.h"
#include "gpu_renderer/view_trace.h"

namespace csgray::viewer {

struct PickResult {
    uint32_t primitive = kNoIndex;  // index into FlatScene::primitives; kNoIndex: background
    int32_t id = -1;                // its input id
};

class CsgViewPass {
public:
    CsgViewPass() = default;
    ~CsgViewPass();
    CsgViewPass(const CsgViewPass&) = delete;
    CsgViewPass& operator=(const CsgViewPass&) = delete;
    Status init(int gl_major, int gl_minor);
    // Uploads the scene and compiles the stack variant it needs; on error the previous scene stays.
    Status set_scene(const FlatScene& scene);
    // Moving objects: from now on pixels trace this object level (core/object_level.h).
    Status set_objects(const ObjectLevel& level);
    // Traces and draws; depth_row is the projection's z row (z_clip = x * z_eye + y; w_clip = -z_eye,
    // or 1 for an orthographic camera).
    void draw(const Camera& camera, int width, int height, int32_t highlight_id, float depth_row_x, float depth_row_y);
    // The colours the pixels are painted with (core/color_scheme.h), from the next draw on.
    void set_look(const Look& look) { look_ = look; }
    // What the last draw saw at pixel (x, y), row 0 at the top.
    PickResult pick(int x, int y) const;

private:
    int gl_major_ = 4, gl_minor_ = 3;
    gpu::GlLimits limits_;
    gpu::GlProgram display_;
    std::map<uint32_t, gpu::GlProgram> trace_programs_;  // by stack size
    const gpu::GlProgram* trace_ = nullptr;
    gpu::ViewTracer tracer_;
    Look look_;
    gpu::GlBuffer pixels_;
    int width_ = 0, height_ = 0;
    GLuint empty_vao_ = 0;
};

}  // namespace csgray::viewer
