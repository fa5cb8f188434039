#include "oracle/oracle_renderer.h"

#include <algorithm>
#include <chrono>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "oracle/oracle.h"

namespace csgray {

namespace {
// Rays per task: an oracle ray costs a pass over every primitive, so small blocks already
// amortise the scheduling.
constexpr size_t kBlock = 64;
}  // namespace

OracleRenderer::OracleRenderer(const FlatScene& scene, RendererOptions options)
    : scene_(scene), options_(options) {}

Status OracleRenderer::trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) {
    auto start = std::chrono::steady_clock::now();
    size_t n = std::min(rays.size(), hits.size());
    auto run = [&] {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kBlock),
                          [&](const tbb::blocked_range<size_t>& r) {
                              for (size_t i = r.begin(); i < r.end(); ++i)
                                  hits[i] = oracle_trace(scene_, rays[i]);
                          });
    };
    if (options_.threads > 0) {
        tbb::task_arena arena(options_.threads);
        arena.execute(run);
    } else {
        run();
    }
    stats.rays += n;
    auto elapsed = std::chrono::steady_clock::now() - start;
    stats.seconds += std::chrono::duration<double>(elapsed).count();
    return Status::success();
}

}  // namespace csgray
