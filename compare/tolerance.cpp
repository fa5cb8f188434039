#include "compare/tolerance.h"

namespace csgray::compare {

namespace {

// Both sides trace the same solid in double precision; depth is stored as float (6e-8 of the
// distance, a few times that of the diagonal), openscad's STL corners as float too.
PairTolerance exact() {
    PairTolerance t;
    t.name = "exact";
    t.reason = "both trace the same solid in double precision: only float storage of depth and STL corners differs";
    t.max_hit_mismatch = 1e-4;
    t.depth_limit = 1e-5;
    t.max_depth_outliers = 1e-4;
    t.normal_limit_degrees = 1.0;
    t.max_normal_outliers = 1e-3;
    t.max_wrong_ids = 1e-3;
    return t;
}

}  // namespace

PairTolerance tolerance_for(const RendererTraits& a, const RendererTraits& b) {
    PairTolerance t = exact();
    if (a.tessellated != b.tessellated) {
        t.name = "tessellated";
        t.reason = "one side traces exact spheres and cones, the other OpenSCAD's polygons: they differ by the chord "
                   "error (0.55% of a radius at $fa=12, more for small $fn), and facet normals by up to half a "
                   "fragment angle, so normals are not judged";
        t.max_hit_mismatch = 0.02;
        t.depth_limit = 0.01;
        t.max_depth_outliers = 0.02;
        t.normal_limit_degrees = -1;
        t.max_wrong_ids = -1;
    } else if (a.float_precision || b.float_precision) {
        t.name = "float";
        t.reason = "the GPU tracer works in float: depth within 1e-5 of the distance (a few times that of the "
                   "diagonal), ids equal on 99.9% of pixels (docs/gpu_renderer.md)";
        t.depth_limit = 1e-4;
        t.max_hit_mismatch = 5e-4;
        t.max_depth_outliers = 1e-3;
    }
    if (!a.leaf_ids || !b.leaf_ids) t.max_wrong_ids = -1;
    return t;
}

PairTolerance against_tolerance(const RendererTraits& r) {
    PairTolerance t = exact();
    t.name = "against";
    t.reason = "the same renderer on two versions of a model: whatever differs beyond rounding is the edit";
    t.max_wrong_ids = -1;  // input indices of two different files need not correspond
    if (r.float_precision) t.depth_limit = 1e-4;
    return t;
}

}  // namespace csgray::compare
