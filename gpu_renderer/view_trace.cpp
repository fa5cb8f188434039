#include "gpu_renderer/view_trace.h"

#include <cmath>

#include "core/flush_tolerance.h"
#include "core/render_frame.h"
#include "core/renderer.h"
#include "gpu_renderer/stack_size.h"

namespace csgray::gpu {

namespace {

constexpr uint32_t kTile = 8;  // local_size_x/y in view_main.comp

}  // namespace

Status ViewTracer::set_scene(const FlatScene& scene, const GlLimits& limits, uint32_t max_iterations) {
    uint32_t stack = 0;
    if (Status st = choose_stack(scene, kMaxGpuStack, stack); !st.ok) return st;
    SceneBuffers buffers;
    if (Status st = buffers.upload(scene, limits); !st.ok) return st;
    scene_ = std::move(buffers);
    stack_ = stack;
    has_scene_ = !scene.empty();
    use_objects_ = false;
    max_iterations_ = max_iterations ? max_iterations : default_iteration_bound(scene);
    flush_tolerance_ = float(flush_tolerance(scene));
    return Status::success();
}

Status ViewTracer::set_objects(const ObjectLevel& level, const GlLimits& limits) {
    if (Status st = scene_.upload_objects(level, limits); !st.ok) return st;
    use_objects_ = true;
    return Status::success();
}

void ViewTracer::dispatch(const GlProgram& program, ViewOutput output, const Camera& camera, int width, int height,
                          const Look& look, int32_t highlight_id, const GlBuffer& out) const {
    // The shader's rays are Camera::primary_ray's (core/camera.h), in float: f + x (th a r) + y (th u).
    const auto [f, r, u, th, a] = camera.basis(width, height);
    scene_.bind();
    out.bind(6);
    glUseProgram(program.id());  // uniforms below go to the bound program
    glUniform2ui(0, GLuint(width), GLuint(height));
    glUniform3f(1, float(camera.eye.x), float(camera.eye.y), float(camera.eye.z));
    glUniform3f(2, float(f.x), float(f.y), float(f.z));
    glUniform3f(3, float(r.x * th * a), float(r.y * th * a), float(r.z * th * a));
    glUniform3f(4, float(u.x * th), float(u.y * th), float(u.z * th));
    glUniform1ui(5, max_iterations_);
    glUniform1f(15, flush_tolerance_);  // csg_flush_tolerance (core/shared/glsl_buffers.glsl)
    glUniform1ui(6, highlight_id < 0 ? 0xffffffffu : GLuint(highlight_id));
    glUniform1ui(7, use_objects_ ? 1u : 0u);  // whole tree, or the moving objects' level
    // core/camera.h's orthographic rays: 0 selects the pinhole.
    const bool ortho = camera.projection == Projection::Orthographic;
    glUniform1f(8, ortho ? float(camera.distance()) : 0.0f);
    glUniform1f(9, ortho ? float(camera.ortho_backoff()) : 0.0f);
    // The look (view_main.comp): base and cut colours, which of them apply, the preview light.
    glUniform3f(10, look.base.r / 255.f, look.base.g / 255.f, look.base.b / 255.f);
    glUniform3f(11, look.cut.r / 255.f, look.cut.g / 255.f, look.cut.b / 255.f);
    glUniform1ui(12, (look.cut_faces ? 1u : 0u) | (look.object_colors ? 2u : 0u));
    Vec3 light = preview_light(camera);
    glUniform3f(13, float(light.x), float(light.y), float(light.z));
    if (output == ViewOutput::Image) {
        // Only the image build declares them (a uniform the program lacks is a GL error).
        glUniform3f(16, look.background.r, look.background.g, look.background.b);
        glUniform3f(17, look.background_bottom.r, look.background_bottom.g, look.background_bottom.b);
    }
    // One invocation per pixel in 8x8 tiles; the shader skips the overhang.
    glDispatchCompute((GLuint(width) + kTile - 1) / kTile, (GLuint(height) + kTile - 1) / kTile, 1);
    // Draws (the viewer's display pass) and read-backs (pick, the headless image) see the writes.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace csgray::gpu
