#include "gpu_renderer/gpu_renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/kernel.h"
#include "gpu_renderer/gl_buffer.h"
#include "gpu_renderer/gpu_device.h"
#include "gpu_renderer/scene_buffers.h"
#include "core/flush_tolerance.h"
#include "gpu_renderer/trace_buffers.h"

namespace csgray {

namespace {

// Rays per dispatch, at most: 32 MB of rays and as much of results, far below any device's
// memory, and short enough per dispatch that a slow ray cannot stall the device for long.
constexpr size_t kMaxBatch = size_t(1) << 20;
constexpr uint32_t kGroupSize = 64;  // local_size_x in trace_main.comp

std::string gl_error_text(GLenum e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "GL error 0x%04x", unsigned(e));
    return buf;
}

}  // namespace

struct GpuRenderer::Impl {
    gpu::GpuDevice* device = nullptr;
    const gpu::GlProgram* program = nullptr;
    gpu::SceneBuffers scene;
    gpu::GlBuffer rays, results;
    size_t batch = 0;  // rays per dispatch, from the limits
    uint32_t stack = 0;
    uint32_t max_iterations = 0;
    bool use_objects = false;
    std::vector<gpu::GpuRay> ray_staging;
    std::vector<gpu::GpuResult> result_staging;
};

GpuRenderer::GpuRenderer(const FlatScene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {}

Status GpuRenderer::create(const FlatScene& scene, const RendererOptions& options, std::unique_ptr<GpuRenderer>& out,
                           const GpuRendererOptions& gpu_options) {
    // The stack check needs no device: a too-deep tree is refused even where GL is missing.
    uint32_t stack = 0;
    if (Status st = gpu::choose_stack(scene, gpu_options.max_stack, stack); !st.ok) return st;
    gpu::GpuDevice* device = nullptr;
    if (Status st = gpu::GpuDevice::get(device); !st.ok) return st;

    std::unique_ptr<GpuRenderer> r(new GpuRenderer(scene));
    Impl& im = *r->impl_;
    im.device = device;
    im.stack = stack;
    im.max_iterations = options.max_iterations ? options.max_iterations : default_iteration_bound(scene);
    const gpu::GlLimits& limits = device->limits();
    im.batch = std::min<size_t>({kMaxBatch, size_t(limits.max_storage_block_bytes / sizeof(gpu::GpuRay)),
                                 size_t(limits.max_work_groups_x) * kGroupSize});
    if (im.batch == 0)  // a device (or CSGRAY_GPU_MAX_STORAGE_BYTES) too small for a single ray
        return Status::error({}, "GPU renderer: this device's shader storage block limit of " +
                                     std::to_string(limits.max_storage_block_bytes) + " bytes cannot hold one ray; use --renderer cpu");
    // Declared after `r`, so it ends first: r's destructor on an error path takes the device again.
    gpu::GpuSession session(*device);
    if (!session.status().ok) return session.status();
    if (Status st = device->trace_program(stack, im.program); !st.ok) return st;
    if (Status st = im.scene.upload(scene, limits); !st.ok) return st;
    // Flushes the uploads and reports any error they raised (e.g. out of device memory).
    if (GLenum e = glGetError(); e != GL_NO_ERROR)
        return Status::error({}, "GPU renderer: uploading the scene failed (" + gl_error_text(e) + "); use --renderer cpu");
    out = std::move(r);
    return Status::success();
}

GpuRenderer::~GpuRenderer() {
    // Buffers are deleted with the context current (GL objects belong to the context). Without
    // one, GL calls are not safe to make at all, so the buffers are left to the process exit.
    gpu::GpuSession session(*impl_->device);
    if (session.status().ok)
        impl_.reset();
    else
        (void)impl_.release();
}

Status GpuRenderer::set_object_transforms(std::span<const Affine> to_world) {
    ObjectLevel level;
    if (Status st = build_object_level(scene_, to_world, level); !st.ok) return st;
    Impl& im = *impl_;
    gpu::GpuSession session(*im.device);
    if (!session.status().ok) return session.status();
    if (Status st = im.scene.upload_objects(level, im.device->limits()); !st.ok) return st;
    if (GLenum e = glGetError(); e != GL_NO_ERROR)
        return Status::error({}, "GPU renderer: uploading the object level failed (" + gl_error_text(e) + ")");
    im.use_objects = true;
    return Status::success();
}

std::string GpuRenderer::device() const { return impl_->device->description(); }
uint32_t GpuRenderer::stack_size() const { return impl_->stack; }

Status GpuRenderer::trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) {
    auto start = std::chrono::steady_clock::now();
    Impl& im = *impl_;
    std::fill(hits.begin(), hits.end(), RayHit{});
    auto finish = [&] {
        stats.rays += rays.size();
        stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return Status::success();
    };
    if (scene_.empty() || rays.empty()) return finish();
    gpu::GpuSession session(*im.device);
    auto fail = [&](Status st) {
        // The rays stay misses; the caller gets the reason instead of a picture.
        (void)finish();
        return st;
    };
    if (!session.status().ok) return fail(session.status());

    size_t batch = std::min(im.batch, rays.size());
    if (im.rays.bytes() < batch * sizeof(gpu::GpuRay)) {
        // Stream: rewritten every dispatch, read once by the shader / by us.
        im.rays.allocate(batch * sizeof(gpu::GpuRay), nullptr, GL_STREAM_DRAW);
        im.results.allocate(batch * sizeof(gpu::GpuResult), nullptr, GL_STREAM_READ);
    }
    im.ray_staging.resize(batch);
    im.result_staging.resize(batch);
    im.scene.bind();
    im.rays.bind(6);
    im.results.bind(7);
    glUseProgram(im.program->id());  // the trace variant for this scene's stack size
    glUniform1ui(1, im.max_iterations);  // the per-ray step bound (uniforms go to the bound program)
    glUniform1ui(2, im.use_objects ? 1u : 0u);  // whole tree, or the object level once objects moved
    glUniform1f(15, float(flush_tolerance(scene_)));  // csg_flush_tolerance (core/shared/glsl_buffers.glsl)

    uint32_t max_depth = 0, max_steps = 0;
    uint64_t aborted = 0;
    for (size_t begin = 0; begin < rays.size(); begin += batch) {
        size_t n = std::min(batch, rays.size() - begin);
        for (size_t i = 0; i < n; ++i) {
            const Ray& r = rays[begin + i];
            im.ray_staging[i] = {{float(r.origin.x), float(r.origin.y), float(r.origin.z), float(r.tmin)},
                                 {float(r.direction.x), float(r.direction.y), float(r.direction.z), 0.f}};
        }
        // This batch's rays into the ray buffer (already bound at 6), and how many there are.
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.rays.id());
        glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(n * sizeof(gpu::GpuRay)), im.ray_staging.data());
        glUniform1ui(0, uint32_t(n));
        // One invocation per ray; the shader skips the tail of the last group.
        glDispatchCompute(GLuint((n + kGroupSize - 1) / kGroupSize), 1, 1);
        // Makes the shader's writes visible to the read-back below.
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.results.id());  // the target of the read-back
        // Waits for the dispatch, then copies the results out.
        glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(n * sizeof(gpu::GpuResult)), im.result_staging.data());
        // Any error raised since the last check (an out-of-memory dispatch, a lost context).
        if (GLenum e = glGetError(); e != GL_NO_ERROR)
            return fail(Status::error({}, "GPU renderer: the trace dispatch failed (" + gl_error_text(e) + ")"));
        for (size_t i = 0; i < n; ++i) {
            const gpu::GpuResult& g = im.result_staging[i];
            max_steps = std::max(max_steps, g.info.z);
            max_depth = std::max(max_depth, g.info.w & 0x7fffffffu);
            aborted += g.info.w >> 31;
            hits[begin + i] =
                to_ray_hit(scene_, g.info.x, g.t_normal.x, {g.t_normal.y, g.t_normal.z, g.t_normal.w}, g.info.y);
        }
    }
    glUseProgram(0);  // leaves no state behind for the next renderer sharing the context
    stats.max_depth = std::max(stats.max_depth, max_depth);
    stats.max_iterations = std::max(stats.max_iterations, max_steps);
    stats.aborted += aborted;
    return finish();
}

}  // namespace csgray
