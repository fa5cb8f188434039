// Per-pixel comparison of two frames rendered with the same camera: hit/miss mismatches, depth
// error relative to the bounds' diagonal, normal angle error and id agreement, judged against a
// PairTolerance away from the edges both frames share (compare/edge_mask.h).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "compare/edge_mask.h"
#include "compare/tolerance.h"
#include "core/frame.h"

namespace csgray::compare {

struct Distribution {
    size_t count = 0;
    double median = 0, p99 = 0, max = 0;
};
// Nearest-rank quantiles; reorders `values`.
Distribution summarize(std::vector<double>& values);

enum class IdClass : uint8_t { NotCompared = 0, Agree = 1, Coincident = 2, Wrong = 3 };

struct DiffOptions {
    Camera camera;        // both frames were rendered with it
    double diagonal = 1;  // of the model's bounds: depth errors are relative to it
    bool compare_ids = false;
    EdgeCriteria edges;
    // For pixels whose ids differ: whether both leaves have a surface at that depth on that
    // pixel's ray, so that either id is right (coincident faces). Absent: every difference is wrong.
    std::function<bool(int px, int py, int32_t id_a, int32_t id_b, double depth)> coincident;
};

struct PairDiff {
    int width = 0, height = 0;
    size_t pixels = 0, edge_pixels = 0;
    size_t hits_a = 0, hits_b = 0;
    size_t hit_mismatch_judged = 0, hit_mismatch_edge = 0;
    size_t both_hit_judged = 0;
    Distribution depth;   // relative to the diagonal, judged both-hit pixels
    size_t depth_outliers = 0;
    Distribution normal;  // degrees
    size_t normal_outliers = 0;
    size_t ids_compared = 0, ids_agree = 0, ids_coincident = 0, ids_wrong = 0;
    std::vector<std::string> violations;  // empty: within tolerance
    bool within_tolerance() const { return violations.empty(); }

    // Per pixel, for the heat maps: the shared-edge mask, NaN where not both hit.
    std::vector<uint8_t> edge;
    std::vector<float> depth_error, normal_error;
    std::vector<IdClass> id_class;
};

// Frames must have the same size.
PairDiff diff_frames(const Frame& a, const Frame& b, const DiffOptions& options, const PairTolerance& tolerance);

}  // namespace csgray::compare
