// Images of a PairDiff, one per quantity, for the HTML report. Pixels excluded as shared edges
// are drawn pale so a reader sees what the tolerance left out.
#pragma once
#include "compare/frame_diff.h"
#include "core/frame.h"

namespace csgray::compare {

// Grey where both hit (A's shading), white where both miss, red: only A hits, blue: only B.
Frame hit_heat_map(const PairDiff& d, const Frame& a, const Frame& b);
// log10 of the relative depth error on a blue-green-yellow-red ramp from 1e-8 to 1e-1 of the
// diagonal; errors above `limit` are red or darker.
Frame depth_heat_map(const PairDiff& d, double limit);
// log10 of the normal angle error from 1e-4 to 30 degrees.
Frame normal_heat_map(const PairDiff& d);
// Grey: same id, yellow: coincident faces (either is right), red: wrong, white: not compared.
Frame id_heat_map(const PairDiff& d, const Frame& a);

}  // namespace csgray::compare
