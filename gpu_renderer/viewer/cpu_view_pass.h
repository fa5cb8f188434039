// The traced part of a viewer frame on the CPU: the Embree tracer (cpu_reference/) renders the
// frame on all cores, the frame goes up as two textures (color, view depth) and a fullscreen
// pass shows it and writes gl_FragDepth, as CsgViewPass does for the GPU tracer. A frame can be
// traced coarse (every `step`-th pixel each way, upscaled) for while the camera moves. Buffers
// are kept across frames. Needs the window's context current for every call.
#pragma once
#include <epoxy/gl.h>

#include <map>
#include <memory>
#include <span>
#include <vector>

#include "core/camera.h"
#include "core/flat_scene.h"
#include "core/render_frame.h"
#include "core/renderer.h"
#include "core/status.h"
#include "gpu_renderer/gl_program.h"
#include "gpu_renderer/viewer/csg_view_pass.h"

namespace csgray::viewer {

class CpuViewPass {
public:
    CpuViewPass() = default;
    ~CpuViewPass();
    CpuViewPass(const CpuViewPass&) = delete;
    CpuViewPass& operator=(const CpuViewPass&) = delete;
    Status init();
    // The tracer keeps a reference: `scene` must stay where it is until clear() or the next
    // set_scene (the viewer calls clear() before it replaces its scene).
    // The scenes must outlive the pass (or the next set_scene / clear); `overlays` are the
    // model's `#` and `%` scenes, composited as render composites them.
    void set_scene(const FlatScene& scene, std::span<const FlatScene> overlays = {});
    void clear();
    // Moving objects: FlatScene::objects' placements from now on.
    Status set_objects(std::span<const Affine> to_world);
    // Traces at ceil(width / step) x ceil(height / step) and uploads the frame.
    Status trace(const Camera& camera, int width, int height, int step, int32_t highlight_id);
    // Shows the last traced frame over the viewport; depth_row is the projection's z row (glOrtho's
    // when ortho: then w_clip = 1).
    void draw(int width, int height, float depth_row_x, float depth_row_y, bool ortho) const;
    // The colours frames are traced in (core/color_scheme.h), as the GPU pass takes them.
    void set_look(const Look& look) { look_ = look; }
    // What the last traced frame saw at viewport pixel (x, y), row 0 at the top.
    PickResult pick(int x, int y) const;
    double trace_seconds() const { return trace_seconds_; }
    int traced_width() const { return frame_w_; }
    int traced_height() const { return frame_h_; }

private:
    Look look_;
    const FlatScene* scene_ = nullptr;
    std::unique_ptr<Renderer> renderer_;
    std::vector<std::unique_ptr<Renderer>> overlay_renderers_;
    std::vector<OverlayPass> overlay_passes_;
    std::map<int, FrameRenderer> frames_;  // by step: the coarse and the full frame keep their buffers
    const Frame* last_ = nullptr;
    int view_w_ = 0, view_h_ = 0, frame_w_ = 0, frame_h_ = 0, step_ = 1;
    double trace_seconds_ = 0;
    std::vector<Rgb8> upload_color_;
    std::vector<float> upload_depth_;
    gpu::GlProgram display_;
    GLuint textures_[2] = {0, 0};  // color, depth
    int texture_w_ = 0, texture_h_ = 0;
    GLuint empty_vao_ = 0;
};

}  // namespace csgray::viewer
