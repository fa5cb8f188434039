// Host mirrors of the trace shader's ray and result records (gpu_renderer/shaders/trace_main.comp):
// two 16-byte members each, so std430 and C++ agree byte for byte.
#pragma once
#include "core/flat_scene.h"

namespace csgray::gpu {

struct GpuRay {
    kernel::vec4 origin_tmin;  // xyz origin, w tmin
    kernel::vec4 direction;    // xyz direction, w unused
};
static_assert(sizeof(GpuRay) == 32);

struct GpuResult {
    kernel::vec4 t_normal;  // x t, yzw world normal (not normalised)
    kernel::uvec4 info;     // x leaf (CSG_NONE: miss), y face (CsgHit::face), z iterations,
                            // w max stack depth | 0x80000000 when the ray was aborted
};
static_assert(sizeof(GpuResult) == 32);

}  // namespace csgray::gpu
