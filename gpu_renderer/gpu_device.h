// The process's one headless GL device: an EGL context, its limits and the compiled trace shader
// variants (one per stack size). Every GpuRenderer shares it, so a test that builds hundreds of
// renderers creates one context and compiles each variant once.
#pragma once
#include <map>
#include <memory>
#include <mutex>

#include "core/status.h"
#include "gpu_renderer/egl_context.h"
#include "gpu_renderer/gl_limits.h"
#include "gpu_renderer/gl_program.h"

namespace csgray::gpu {

class GpuDevice {
public:
    // Creates the device on first call. A failure is remembered and returned to every caller, so
    // a machine without GL pays for the attempt once.
    static Status get(GpuDevice*& out);

    const GlLimits& limits() const { return limits_; }
    const std::string& description() const { return context_.description(); }
    // The trace shader for a stack size, compiled on first use. Call inside a GpuSession.
    Status trace_program(uint32_t stack, const GlProgram*& out);
    // The viewer's shader (view_main.comp) built to write finished images (CSG_VIEW_IMAGE), for
    // GpuFrameTracer; compiled on first use. Call inside a GpuSession.
    Status view_image_program(uint32_t stack, const GlProgram*& out);

private:
    friend class GpuSession;
    GpuDevice() = default;
    EglContext context_;
    GlLimits limits_;
    std::map<uint32_t, GlProgram> programs_, view_programs_;
    std::mutex mutex_;
};

// Holds the device for one piece of GL work: the lock (GL contexts are single-threaded) and the
// context current on this thread, released again at the end so the next caller may be another thread.
class GpuSession {
public:
    explicit GpuSession(GpuDevice& device);
    ~GpuSession();
    GpuSession(const GpuSession&) = delete;
    GpuSession& operator=(const GpuSession&) = delete;
    const Status& status() const { return status_; }

private:
    GpuDevice& device_;
    std::lock_guard<std::mutex> lock_;
    Status status_;
};

}  // namespace csgray::gpu
