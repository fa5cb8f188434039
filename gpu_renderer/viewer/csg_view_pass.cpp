#include "gpu_renderer/viewer/csg_view_pass.h"

#include <cmath>

#include "gpu_renderer/kernel_source.h"
#include "gpu_renderer/stack_size.h"
#include "gpu_renderer/kViewShader.h"
#include "gpu_renderer/kViewDisplayFrag.h"
#include "gpu_renderer/kViewDisplayVert.h"

namespace csgray::viewer {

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
    if (Status st = tracer_.set_scene(scene, limits_); !st.ok) return st;
    trace_ = &it->second;
    return Status::success();
}

Status CsgViewPass::set_objects(const ObjectLevel& level) { return tracer_.set_objects(level, limits_); }

void CsgViewPass::draw(const Camera& camera, int width, int height, int32_t highlight_id, float depth_row_x,
                       float depth_row_y) {
    if (!tracer_.has_scene() || width <= 0 || height <= 0) {
        width_ = height_ = 0;
        return;
    }
    if (width != width_ || height != height_) {
        // Dynamic copy: rewritten by the compute pass every frame, read by the display pass.
        pixels_.allocate(size_t(width) * size_t(height) * sizeof(gpu::ViewPixel), nullptr, GL_DYNAMIC_COPY);
        width_ = width, height_ = height;
    }
    tracer_.dispatch(*trace_, gpu::ViewOutput::Pixels, camera, width, height, look_, highlight_id, pixels_);
    const bool ortho = camera.projection == Projection::Orthographic;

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
    gpu::ViewPixel px;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, pixels_.id());  // the target of the read-back
    // One pixel back from the device (waits for the frame's dispatch).
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, GLintptr((size_t(y) * width_ + x) * sizeof(gpu::ViewPixel)),
                       sizeof(gpu::ViewPixel), &px);
    if (px.info.x == CSG_NONE) return out;
    out.primitive = px.info.x;
    out.id = int32_t(px.info.y);
    return out;
}

}  // namespace csgray::viewer
