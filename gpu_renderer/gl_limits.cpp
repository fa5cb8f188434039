#include "gpu_renderer/gl_limits.h"

#include <epoxy/gl.h>

#include <cstdlib>
#include <string>

namespace csgray::gpu {

GlLimits query_gl_limits() {
    GlLimits l;
    GLint64 block = 0;
    // 64-bit query: some drivers report 2 GiB or more, which overflows glGetIntegerv.
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
    l.max_storage_block_bytes = uint64_t(block > 0 ? block : 0);
    // CSGRAY_GPU_MAX_STORAGE_BYTES lowers the limit (never raises it), so that the refusal of a
    // scene larger than the device holds can be tested without a scene of gigabytes.
    if (const char* cap = std::getenv("CSGRAY_GPU_MAX_STORAGE_BYTES"); cap && *cap) {
        char* end = nullptr;
        unsigned long long v = std::strtoull(cap, &end, 10);
        if (end && *end == '\0' && v < l.max_storage_block_bytes) l.max_storage_block_bytes = v;
    }
    GLint groups = 0;
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &groups);  // per-dispatch cap along x
    l.max_work_groups_x = uint32_t(groups > 0 ? groups : 0);
    GLint blocks = 0;
    glGetIntegerv(GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS, &blocks);  // the tracer uses bindings 0-7
    l.max_storage_bindings = uint32_t(blocks > 0 ? blocks : 0);
    return l;
}

}  // namespace csgray::gpu
