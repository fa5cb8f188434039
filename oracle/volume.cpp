#include "oracle/volume.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "oracle/local_frame.h"
#include "oracle/membership.h"
#include "oracle/primitive_crossings.h"

namespace csgray {

namespace {

struct PrimitiveBox {
    double x0 = kInfinity, y0 = kInfinity, x1 = -kInfinity, y1 = -kInfinity;
};

// Inside length of the vertical line through (x, y), from z0 upwards.
double inside_length(const FlatScene& scene, const std::vector<oracle::LocalFrame>& frames,
                     const std::vector<PrimitiveBox>& boxes, double x, double y, double z0,
                     std::vector<oracle::PrimitiveLine>& lines, std::vector<double>& events,
                     std::vector<uint8_t>& inside, std::vector<uint8_t>& scratch) {
    size_t n = scene.primitives.size();
    Vec3 o{x, y, z0}, d{0, 0, 1};
    events.clear();
    for (size_t p = 0; p < n; ++p) {
        lines[p] = {};  // an empty interval: what a ray outside the primitive's box meets
        const PrimitiveBox& b = boxes[p];
        if (x < b.x0 || x > b.x1 || y < b.y0 || y > b.y1) continue;
        lines[p] = oracle::primitive_line(scene, uint32_t(p), frames[p].point(o), frames[p].vector(d));
        if (lines[p].is_interval) {
            if (!lines[p].interval.empty()) {
                events.push_back(lines[p].interval.t_in);
                events.push_back(lines[p].interval.t_out);
            }
        } else {
            for (const auto& c : lines[p].crossings) events.push_back(c.t);
        }
    }
    std::sort(events.begin(), events.end());
    events.erase(std::unique(events.begin(), events.end()), events.end());
    double total = 0;
    for (size_t k = 0; k + 1 < events.size(); ++k) {
        double a = events[k], b = events[k + 1];
        if (!(b > a) || !std::isfinite(a) || !std::isfinite(b)) continue;
        double mid = 0.5 * (a + b);
        for (size_t p = 0; p < n; ++p) {
            const oracle::PrimitiveLine& l = lines[p];
            if (l.is_interval) {
                inside[p] = l.interval.contains_after(mid);
            } else {
                // Along a line the crossings of a closed surface alternate; the last one before
                // the sample says which side it is on (two triangles at one edge agree).
                uint8_t in = 0;
                for (const auto& c : l.crossings)
                    if (c.t <= mid) in = c.enter;
                inside[p] = in;
            }
        }
        if (oracle::tree_contains(scene, inside, scratch)) total += b - a;
    }
    return total;
}

}  // namespace

double oracle_volume(const FlatScene& scene, const VolumeOptions& options) {
    if (scene.empty() || scene.bounds.empty()) return 0;
    size_t n = scene.primitives.size();
    std::vector<oracle::LocalFrame> frames;
    frames.reserve(n);
    for (const auto& p : scene.primitives) frames.emplace_back(p);
    // Leaves carry their primitive's world box: rays outside it skip that primitive.
    std::vector<PrimitiveBox> boxes(n);
    for (const auto& node : scene.nodes) {
        if (node.info.x != CSG_LEAF) continue;
        PrimitiveBox& b = boxes[node.info.y];
        b.x0 = std::min(b.x0, double(node.box_min.x)), b.y0 = std::min(b.y0, double(node.box_min.y));
        b.x1 = std::max(b.x1, double(node.box_max.x)), b.y1 = std::max(b.y1, double(node.box_max.y));
    }
    for (PrimitiveBox& b : boxes) {  // float boxes: widen by their rounding
        double e = 1e-6 * (std::fabs(b.x0) + std::fabs(b.x1) + std::fabs(b.y0) + std::fabs(b.y1)) + 1e-9;
        b.x0 -= e, b.y0 -= e, b.x1 += e, b.y1 += e;
    }
    const Box& box = scene.bounds;
    Vec3 e = box.extent();
    double cell = std::max(e.x, e.y) / std::max(options.resolution, 1);
    if (!(cell > 0)) return 0;
    int nx = std::max(1, int(std::ceil(e.x / cell))), ny = std::max(1, int(std::ceil(e.y / cell)));
    double z0 = box.min.z - 1 - 0.01 * e.z;
    // One ray per cell at a pseudo-random point inside it: faces parallel to the rays (a box's
    // sides) then cut the cells at varying offsets and the errors along them cancel, where a
    // regular grid would err the same way in every cell along the face.
    auto jitter = [](int i, int j, uint64_t axis) {
        uint64_t h = (uint64_t(uint32_t(i)) << 32 | uint32_t(j)) * 0x9E3779B97F4A7C15ull + axis * 0xBF58476D1CE4E5B9ull;
        h ^= h >> 31, h *= 0x94D049BB133111EBull, h ^= h >> 29;
        return double(h >> 11) * 0x1.0p-53;
    };
    double sum = tbb::parallel_reduce(
        tbb::blocked_range<int>(0, ny), 0.0,
        [&](const tbb::blocked_range<int>& rows, double acc) {
            std::vector<oracle::PrimitiveLine> lines(n);
            std::vector<double> events;
            std::vector<uint8_t> inside(n), scratch;
            for (int j = rows.begin(); j != rows.end(); ++j)
                for (int i = 0; i < nx; ++i)
                    acc += inside_length(scene, frames, boxes, box.min.x + (i + jitter(i, j, 1)) * cell,
                                         box.min.y + (j + jitter(i, j, 2)) * cell, z0, lines, events, inside, scratch);
            return acc;
        },
        [](double a, double b) { return a + b; });
    return sum * cell * cell;
}

}  // namespace csgray
