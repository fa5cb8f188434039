// What each renderer computes, and from that how closely two of them must agree. The numbers
// and the reasons for them are documented in docs/compare.md; change both together.
#pragma once
#include <string>

namespace csgray::compare {

struct RendererTraits {
    std::string name;
    // The surface traced is a tessellation of smooth primitives the other renderers may trace
    // exactly (openscad's mesh, the CGAL mesh, when csgray's fidelity is smooth).
    bool tessellated = false;
    bool float_precision = false;  // single-precision arithmetic (the GPU tracer)
    bool leaf_ids = true;          // ids are the input index of the leaf (not so for openscad's mesh)
};

struct PairTolerance {
    std::string name;    // "exact", "float", "tessellated", "against"
    std::string reason;  // one sentence, copied into the report
    // Every limit is on a fraction of the judged (non-edge) pixels, so that a handful of pixels
    // where an edge crosses a sample point in an unlucky way do not fail a model, while a
    // systematic error (a wrong surface, a missing part) does.
    double max_hit_mismatch = 0;      // fraction of judged pixels hit in one frame only
    double depth_limit = 0;           // |depth_a - depth_b| / diagonal above this is an outlier
    double max_depth_outliers = 0;    // fraction of judged both-hit pixels
    double normal_limit_degrees = 0;  // < 0: normals not judged
    double max_normal_outliers = 0;   // fraction of judged both-hit pixels
    double max_wrong_ids = 0;         // < 0: ids not judged; fraction of compared pixels whose ids
                                      // differ where no coincident face explains it
};

PairTolerance tolerance_for(const RendererTraits& a, const RendererTraits& b);

// --against: one renderer on two versions of a model; any difference beyond rounding is an edit.
PairTolerance against_tolerance(const RendererTraits& r);

}  // namespace csgray::compare
