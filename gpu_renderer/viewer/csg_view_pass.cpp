#include "gpu_renderer/viewer/csg_view_pass.h"

#include <cmath>

#include "core/render_frame.h"
#include "core/renderer.h"
#include "gpu_renderer/kernel_source.h"
#include "core/flush_tolerance.h"
#include "gpu_renderer/stack_size.h"
#include "gpu_renderer/kViewShader.h"
#include "gpu_renderer/kViewDisplayFrag.h"
#include "gpu_renderer/kViewDisplayVert.h"

namespace csgray::viewer {

namespace {

// Mirror of ViewPixel in shaders/view_main.comp.
struct ViewPixel {
    kernel::vec4 color_t;
    kernel::uvec4 info;
};
static_assert(sizeof(ViewPixel) == 32);

constexpr uint32_t kTile = 8;  // local_size_x/y in view_main.comp

}  // namespace

CsgViewPass::~CsgViewPass() {
    if (empty_vao_) glDeleteVertexArrays(1, &empty_vao_);
}

Status CsgViewPass::init(int gl_major, int gl_minor) {
    gl_major_ = gl_major, gl_minor_ = gl_minor;
    limits_ = gpu::query_gl_limits();
    // Core profile draws need a vertex array object even when no attribute is read.
    glGenVertexArrays(1, &empty_vao_);
    return display_.compile_graphics(gpu::kViewDisplayVert, gpu::kViewDisplayFrag, "viewer display shader");
}

Status CsgViewPass::set_scene(const FlatScene& scene) {
    uint32_t stack = 0;
    if (Status st = gpu::choose_stack(scene, gpu::kMaxGpuStack, stack); !st.ok) return st;
    auto it = trace_programs_.find(stack);
    if (it == trace_programs_.end()) {
        gpu::GlProgram p;
        std::string source = gpu::shader_source(gpu::kViewShader, gl_major_, gl_minor_, stack);
        if (Status st = p.compile_compute(source, "viewer trace shader (stack " + std::to_string(stack) + ")"); !st.ok)
            return st;
        it = trace_programs_.emplace(stack, std::move(p)).first;
    }
    gpu::SceneBuffers buffers;
    if (Status st = buffers.upload(scene, limits_); !st.ok) return st;
    scene_ = std::move(buffers);
    trace_ = &it->second;
    has_scene_ = !scene.empty();
    use_objects_ = false;
    max_iterations_ = default_iteration_bound(scene);
    flush_tolerance_ = float(flush_tolerance(scene));
    return Status::success();
}

Status CsgViewPass::set_objects(const ObjectLevel& level) {
    if (Status st = scene_.upload_objects(level, limits_); !st.ok) return st;
    use_objects_ = true;
    return Status::success();
}

void CsgViewPass::draw(const Camera& camera, int width, int height, int32_t highlight_id, float depth_row_x,
                       float depth_row_y) {
    if (!has_scene_ || width <= 0 || height <= 0) {
        width_ = height_ = 0;
        return;
    }
    if (width != width_ || height != height_) {
        // Dynamic copy: rewritten by the compute pass every frame, read by the display pass.
        pixels_.allocate(size_t(width) * size_t(height) * sizeof(ViewPixel), nullptr, GL_DYNAMIC_COPY);
        width_ = width, height_ = height;
    }
    Vec3 f = normalize(camera.target - camera.eye);
    Vec3 r = normalize(cross(f, camera.up));
    Vec3 u = cross(r, f);
    double th = std::tan(camera.fov_degrees * 3.14159265358979323846 / 360.0);
    double a = double(width) / double(height);
    scene_.bind();
    pixels_.bind(6);
    glUseProgram(trace_->id());  // uniforms below go to the bound program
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
    glUniform3f(10, look_.base.r / 255.f, look_.base.g / 255.f, look_.base.b / 255.f);
    glUniform3f(11, look_.cut.r / 255.f, look_.cut.g / 255.f, look_.cut.b / 255.f);
    glUniform1ui(12, (look_.cut_faces ? 1u : 0u) | (look_.object_colors ? 2u : 0u));
    Vec3 light = preview_light(camera);
    glUniform3f(13, float(light.x), float(light.y), float(light.z));
    // One invocation per pixel in 8x8 tiles; the shader skips the overhang.
    glDispatchCompute((GLuint(width) + kTile - 1) / kTile, (GLuint(height) + kTile - 1) / kTile, 1);
    // The fragment shader reads what the compute shader wrote; pick() reads it back.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);

    glUseProgram(display_.id());  // the fullscreen pass: reads the pixels, writes color and depth
    glUniform2ui(0, GLuint(width), GLuint(height));
    glUniform2f(1, depth_row_x, depth_row_y);
    glUniform1ui(2, ortho ? 1u : 0u);
    // Always: the traced depth replaces the cleared one; what comes later tests against it.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glBindVertexArray(empty_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);  // one triangle covering the viewport
    glBindVertexArray(0);
    glDepthFunc(GL_LESS);
    glUseProgram(0);
}

PickResult CsgViewPass::pick(int x, int y) const {
    PickResult out;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return out;
    ViewPixel px;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, pixels_.id());  // the target of the read-back
    // One pixel back from the device (waits for the frame's dispatch).
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, GLintptr((size_t(y) * width_ + x) * sizeof(ViewPixel)),
                       sizeof(ViewPixel), &px);
    if (px.info.x == CSG_NONE) return out;
    out.primitive = px.info.x;
    out.id = int32_t(px.info.y);
    return out;
}

}  // namespace csgray::viewer
