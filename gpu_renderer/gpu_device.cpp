#include "gpu_renderer/gpu_device.h"

#include "gpu_renderer/kernel_source.h"
#include "gpu_renderer/kTraceShader.h"
#include "gpu_renderer/kViewShader.h"

namespace csgray::gpu {

Status GpuDevice::get(GpuDevice*& out) {
    static std::mutex creation;
    // Never destroyed: the driver's own exit-time teardown (llvmpipe's threads, the NVIDIA
    // driver's atexit handlers) runs in an unspecified order relative to static destructors, and
    // the OS frees the context at exit anyway.
    static GpuDevice* device = nullptr;
    static Status failure;
    std::lock_guard<std::mutex> lock(creation);
    out = nullptr;
    if (!device && failure.ok) {
        auto d = std::unique_ptr<GpuDevice>(new GpuDevice());
        failure = d->context_.create();
        if (failure.ok) {
            if (!(failure = d->context_.make_current()).ok) return failure;  // remembered
            d->limits_ = query_gl_limits();
            d->context_.release();
            // Bindings 0-5 hold the scene, 6 and 7 the rays and results.
            if (d->limits_.max_storage_bindings < 8)
                failure = Status::error({}, "GPU renderer: " + d->description() + " offers " +
                                                std::to_string(d->limits_.max_storage_bindings) +
                                                " shader storage blocks to compute shaders, fewer than the 8 the tracer "
                                                "needs; use --renderer cpu");
            else
                device = d.release();
        }
    }
    out = device;
    return failure;
}

Status GpuDevice::trace_program(uint32_t stack, const GlProgram*& out) {
    auto it = programs_.find(stack);
    if (it == programs_.end()) {
        GlProgram p;
        std::string source = shader_source(kTraceShader, context_.gl_major(), context_.gl_minor(), stack);
        if (Status st = p.compile_compute(source, "trace shader (stack " + std::to_string(stack) + ")"); !st.ok)
            return st;
        it = programs_.emplace(stack, std::move(p)).first;
    }
    out = &it->second;
    return Status::success();
}

Status GpuDevice::view_image_program(uint32_t stack, const GlProgram*& out) {
    auto it = view_programs_.find(stack);
    if (it == view_programs_.end()) {
        GlProgram p;
        std::string source =
            shader_source(kViewShader, context_.gl_major(), context_.gl_minor(), stack, "#define CSG_VIEW_IMAGE 1\n");
        if (Status st = p.compile_compute(source, "frame shader (stack " + std::to_string(stack) + ")"); !st.ok)
            return st;
        it = view_programs_.emplace(stack, std::move(p)).first;
    }
    out = &it->second;
    return Status::success();
}

GpuSession::GpuSession(GpuDevice& device) : device_(device), lock_(device.mutex_) {
    status_ = device_.context_.make_current();
}

GpuSession::~GpuSession() {
    if (status_.ok) device_.context_.release();
}

}  // namespace csgray::gpu
