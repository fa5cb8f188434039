// Silhouette-edge masks: the pixels where two correct renderings of the same solid may still
// disagree because an edge passes within a pixel of the sample point (a silhouette, a step in
// depth, a crease). Tolerances exclude them; everything else must agree.
#pragma once
#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/frame.h"

namespace csgray::compare {

struct EdgeCriteria {
    // Two neighbouring hit points are on one surface when the segment between them lies within
    // about 30 degrees of the first one's tangent plane (|n . d| <= 0.5 |d|); otherwise the
    // depth steps there (an occluding edge). Measured against the tangent plane rather than as
    // a depth difference, so that a face seen at a grazing angle, whose depth changes fast from
    // pixel to pixel, is not mistaken for an edge.
    double step_slope = 0.5;
    // Neighbouring normals further apart than this are a crease. Faceted and smooth renderings
    // of the same model differ there by definition.
    double crease_degrees = 20;
    // Edges are two pixels wide already (both sides of a discontinuity are marked), so at 0 an
    // edge that moved by one pixel between the frames is excluded and one that moved by two is
    // not: a real change stays visible.
    int radius = 0;  // extra pixels an edge may be away, in both frames
};

// 1 where a pixel differs from one of its 8 neighbours by hit/miss, a depth step or a crease.
// `camera` is the one the frame was rendered with (for the hit points).
std::vector<uint8_t> edge_pixels(const Frame& f, const Camera& camera, const EdgeCriteria& c = {});

// 1 where BOTH frames have an edge pixel within `radius` pixels. Requiring both means an edge that
// moved by about a pixel is excluded, while a real change (a hole moved by several pixels, a
// spurious gap that one renderer alone shows) is not: it is an edge in one frame only.
std::vector<uint8_t> shared_edge_mask(const Frame& a, const Frame& b, const Camera& camera, const EdgeCriteria& c = {});

}  // namespace csgray::compare
