#include "gpu_renderer/gpu_frame_tracer.h"

#include <epoxy/gl.h>

#include <chrono>
#include <cstdio>

#include "core/object_level.h"
#include "core/render_frame.h"
#include "gpu_renderer/gl_buffer.h"
#include "gpu_renderer/gpu_device.h"
#include "gpu_renderer/stack_size.h"
#include "gpu_renderer/view_trace.h"

namespace csgray {

namespace {

std::string gl_error_text(GLenum e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "GL error 0x%04x", unsigned(e));
    return buf;
}

}  // namespace

double DeviceImage::hit_fraction() const {
    if (rgba.empty()) return 0;
    size_t hits = 0;
    for (size_t i = 0; i < rgba.size(); ++i) hits += hit(i);
    return double(hits) / double(rgba.size());
}

struct GpuFrameTracer::Impl {
    gpu::GpuDevice* device = nullptr;
    const gpu::GlProgram* program = nullptr;
    gpu::ViewTracer tracer;
    gpu::GlBuffer image;
};

GpuFrameTracer::GpuFrameTracer(const FlatScene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {}

Status GpuFrameTracer::create(const FlatScene& scene, const RendererOptions& options,
                              std::unique_ptr<GpuFrameTracer>& out) {
    // The stack check needs no device, as in GpuRenderer::create.
    uint32_t stack = 0;
    if (Status st = gpu::choose_stack(scene, gpu::kMaxGpuStack, stack); !st.ok) return st;
    gpu::GpuDevice* device = nullptr;
    if (Status st = gpu::GpuDevice::get(device); !st.ok) return st;
    std::unique_ptr<GpuFrameTracer> t(new GpuFrameTracer(scene));
    Impl& im = *t->impl_;
    im.device = device;
    // Declared after `t`, so it ends first: t's destructor on an error path takes the device again.
    gpu::GpuSession session(*device);
    if (!session.status().ok) return session.status();
    if (Status st = im.tracer.set_scene(scene, device->limits(), options.max_iterations); !st.ok) return st;
    if (Status st = device->view_image_program(im.tracer.stack(), im.program); !st.ok) return st;
    if (GLenum e = glGetError(); e != GL_NO_ERROR)
        return Status::error({}, "GPU renderer: uploading the scene failed (" + gl_error_text(e) + "); use --renderer cpu");
    out = std::move(t);
    return Status::success();
}

GpuFrameTracer::~GpuFrameTracer() {
    // GL objects go with the context current; without one they are left to the process exit.
    gpu::GpuSession session(*impl_->device);
    if (session.status().ok)
        impl_.reset();
    else
        (void)impl_.release();
}

std::string GpuFrameTracer::device() const { return impl_->device->description(); }

Status GpuFrameTracer::set_object_transforms(std::span<const Affine> to_world) {
    ObjectLevel level;
    if (Status st = build_object_level(scene_, to_world, level); !st.ok) return st;
    gpu::GpuSession session(*impl_->device);
    if (!session.status().ok) return session.status();
    if (Status st = impl_->tracer.set_objects(level, impl_->device->limits()); !st.ok) return st;
    if (GLenum e = glGetError(); e != GL_NO_ERROR)
        return Status::error({}, "GPU renderer: uploading the object level failed (" + gl_error_text(e) + ")");
    return Status::success();
}

Status GpuFrameTracer::render(const Camera& camera, int width, int height, const Look& look, DeviceImage& out,
                              TraceStats& stats) {
    auto start = std::chrono::steady_clock::now();
    out.width = width, out.height = height;
    const size_t pixels = size_t(width) * size_t(height);
    out.rgba.resize(pixels);
    auto finish = [&] {
        stats.rays += pixels;
        stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    if (pixels == 0) return finish(), Status::success();
    Impl& im = *impl_;
    const size_t bytes = pixels * gpu::ViewTracer::bytes_per_pixel(gpu::ViewOutput::Image);
    if (bytes > im.device->limits().max_storage_block_bytes)
        return Status::error({}, "GPU renderer: a " + std::to_string(width) + "x" + std::to_string(height) +
                                     " image needs " + std::to_string(bytes) +
                                     " bytes, more than this device's shader storage block limit; use a smaller --size");
    gpu::GpuSession session(*im.device);
    if (!session.status().ok) return finish(), session.status();
    if (!im.tracer.has_scene()) {
        // Nothing to trace: the background alone, as the batch path paints it.
        for (size_t i = 0; i < pixels; ++i) {
            Rgb8 c = background_row(look, int(i / size_t(width)), height);
            out.rgba[i] = c.r | (uint32_t(c.g) << 8) | (uint32_t(c.b) << 16);
        }
        return finish(), Status::success();
    }
    if (im.image.bytes() != bytes)  // rewritten by the shader every frame, read back once
        im.image.allocate(bytes, nullptr, GL_STREAM_READ);
    im.tracer.dispatch(*im.program, gpu::ViewOutput::Image, camera, width, height, look, -1, im.image);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.image.id());  // the target of the read-back
    // The frame's one transfer: waits for the dispatch, then copies the image out.
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(bytes), out.rgba.data());
    glUseProgram(0);  // leaves no state behind for the next user of the context
    GLenum e = glGetError();
    finish();
    if (e != GL_NO_ERROR) {
        std::fill(out.rgba.begin(), out.rgba.end(), 0u);
        return Status::error({}, "GPU renderer: the frame dispatch failed (" + gl_error_text(e) + ")");
    }
    return Status::success();
}

}  // namespace csgray
