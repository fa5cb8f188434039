#include "gpu_renderer/viewer/cpu_view_pass.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

#include "cpu_reference/embree_renderer.h"
#include <limits>

#include "gpu_renderer/kViewCpuFrameFrag.h"
#include "gpu_renderer/kViewDisplayVert.h"

namespace csgray::viewer {

CpuViewPass::~CpuViewPass() {
    if (textures_[0]) glDeleteTextures(2, textures_);
    if (empty_vao_) glDeleteVertexArrays(1, &empty_vao_);
}

Status CpuViewPass::init() {
    glGenTextures(2, textures_);
    glGenVertexArrays(1, &empty_vao_);
    return display_.compile_graphics(gpu::kViewDisplayVert, gpu::kViewCpuFrameFrag, "viewer CPU frame shader");
}

void CpuViewPass::set_scene(const FlatScene& scene, std::span<const FlatScene> overlays) {
    clear();
    scene_ = &scene;
    renderer_ = std::make_unique<EmbreeRenderer>(scene);  // all cores
    for (const FlatScene& o : overlays) {
        overlay_renderers_.push_back(std::make_unique<EmbreeRenderer>(o));
        overlay_passes_.push_back({overlay_renderers_.back().get(), &o});
    }
}

void CpuViewPass::clear() {
    overlay_passes_.clear();
    overlay_renderers_.clear();
    renderer_.reset();
    scene_ = nullptr;
    last_ = nullptr;
    frames_.clear();
}

Status CpuViewPass::set_objects(std::span<const Affine> to_world) {
    if (!renderer_) return Status::success();
    return renderer_->set_object_transforms(to_world);
}

Status CpuViewPass::trace(const Camera& camera, int width, int height, int step, int32_t highlight_id) {
    if (!renderer_ || width <= 0 || height <= 0) return Status::success();
    step = std::max(step, 1);
    const int w = (width + step - 1) / step, h = (height + step - 1) / step;
    const auto t0 = std::chrono::steady_clock::now();
    FrameRenderer& fr = frames_[step];
    TraceStats stats;
    Status st = fr.render(*renderer_, *scene_, camera, w, h, stats, look_, overlay_passes_);
    const Frame& f = fr.frame();
    last_ = &f;
    view_w_ = width, view_h_ = height, frame_w_ = w, frame_h_ = h, step_ = step;
    // The depth the display pass needs is along the view axis (as the GPU pass writes it); the
    // frame's is along each unit ray. From the ray itself, so any projection core/camera.h
    // makes comes out right.
    const Vec3 forward = normalize(camera.target - camera.eye);
    const PrimaryRays rays(camera, w, h);
    upload_color_.resize(f.color.size());
    upload_depth_.resize(f.depth.size());
    tbb::parallel_for(tbb::blocked_range<int>(0, h, 16), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y != rows.end(); ++y)
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * w + x;
                Rgb8 c = f.color[i];
                // The GPU pass's highlight: 60% toward pink.
                if (highlight_id >= 0 && f.id[i] == highlight_id) {
                    auto mix = [](uint8_t a, double b) { return uint8_t(std::lround(a * 0.4 + 255.0 * b * 0.6)); };
                    c = {mix(c.r, 1.0), mix(c.g, 0.35), mix(c.b, 0.65)};
                }
                upload_color_[i] = c;
                if (f.id[i] < 0) {
                    // Not 0: an ortho view's depth is negative where the model lies behind the eye.
                    upload_depth_[i] = std::numeric_limits<float>::infinity();
                    continue;
                }
                const Ray r = rays(x, y);
                upload_depth_[i] = float(dot(r.origin + r.direction * double(f.depth[i]) - camera.eye, forward));
            }
    });
    trace_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // tightly packed RGB rows
    // Same size as the texture has: rewrite it in place rather than reallocate its storage.
    const bool same_size = w == texture_w_ && h == texture_h_;
    texture_w_ = w, texture_h_ = h;
    glBindTexture(GL_TEXTURE_2D, textures_[0]);
    if (same_size) glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, upload_color_.data());
    else glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, upload_color_.data());
    // Full resolution: one texel per pixel, exact. Coarse: smoothed while it moves.
    const GLint filter = step > 1 ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, textures_[1]);
    if (same_size) glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RED, GL_FLOAT, upload_depth_.data());
    else glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, w, h, 0, GL_RED, GL_FLOAT, upload_depth_.data());
    // Depth is never interpolated: a blend of a hit and a miss is neither.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return st;
}

void CpuViewPass::draw(int width, int height, float depth_row_x, float depth_row_y, bool ortho) const {
    if (!last_) return;
    glUseProgram(display_.id());
    glUniform2f(0, float(width), float(height));
    glUniform2f(1, depth_row_x, depth_row_y);
    glUniform1ui(2, ortho ? 1u : 0u);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, textures_[0]);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, textures_[1]);
    // Always: the traced depth replaces the cleared one; what comes later tests against it.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glBindVertexArray(empty_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthFunc(GL_LESS);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
}

PickResult CpuViewPass::pick(int x, int y) const {
    PickResult out;
    if (!last_ || !scene_ || x < 0 || y < 0 || x >= view_w_ || y >= view_h_) return out;
    const int fx = std::min(x / step_, frame_w_ - 1), fy = std::min(y / step_, frame_h_ - 1);
    const int32_t id = last_->id[size_t(fy) * frame_w_ + fx];
    if (id < 0) return out;
    // The frame keeps input ids; the primitive with that id names the kind and the source line.
    for (size_t i = 0; i < scene_->primitives.size(); ++i)
        if (int32_t(scene_->primitives[i].info.y) == id) {
            out.primitive = uint32_t(i);
            out.id = id;
            break;
        }
    return out;
}

}  // namespace csgray::viewer
