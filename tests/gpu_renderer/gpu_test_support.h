// Whether this machine can make the GPU tracer's GL context (Mesa llvmpipe counts). Tests that
// need it skip with the reason where it cannot; tools/bootstrap.sh installs Mesa so CI runs them.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/flat_scene.h"
#include "gpu_renderer/gpu_renderer.h"

namespace csgray::test {

// Probes once per process with an empty scene (no stack or buffer limits involved).
inline const Status& gpu_probe() {
    static const Status status = [] {
        static FlatScene empty;
        std::unique_ptr<GpuRenderer> r;
        Status st = GpuRenderer::create(empty, {}, r);
        if (st.ok) std::printf("GPU device: %s\n", r->device().c_str());
        return st;
    }();
    return status;
}

}  // namespace csgray::test

#define CSGRAY_SKIP_WITHOUT_GPU()                                                                   \
    do {                                                                                            \
        if (!::csgray::test::gpu_probe().ok)                                                        \
            GTEST_SKIP() << "no GL context: " << ::csgray::test::gpu_probe().to_string();          \
    } while (0)
