// What counts as flush: crossings of two operands closer than this world distance along a ray
// are one event, as the exact boolean sees coincident faces (docs/traversal.md, "Flush faces").
// A property of the model, not of a tracer: the kernel (core/kernel.cpp, the GPU's uniform) and
// the oracle (oracle/oracle.cpp) both read it from here.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/flat_scene.h"

namespace csgray {

// 1e-5 of the model's scale: the larger of its diagonal and its farthest coordinate from the
// origin. The flat arrays store transforms and vertices in float, so a face is placed to ~1e-7 of
// that scale and two representations of one plane differ by a few 1e-7 whatever the tracer
// computes in; 1e-5 leaves a factor of ~30 for rays down to ~2 degrees from grazing, and is 1 um
// on a 100 mm part. An unbounded side (a half-space polyhedron) says nothing about the scale.
// 0 for an empty scene.
inline double flush_tolerance(const FlatScene& scene) {
    if (scene.empty() || scene.bounds.empty()) return 0;
    const Box& b = scene.bounds;
    double scale = 0;
    for (double c : {b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z})
        if (std::isfinite(c)) scale = std::max(scale, std::abs(c));
    if (double d = b.diagonal(); std::isfinite(d)) scale = std::max(scale, d);
    constexpr double kFlushRelative = 1e-5;
    return kFlushRelative * scale;
}

}  // namespace csgray
