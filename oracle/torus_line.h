// The oracle's own torus: where a whole line meets the ring of major radius 1 around the local z
// axis with tube radius m, by Ferrari's closed form for the quartic, each root polished by
// Newton's method on the quartic in double. A different algorithm from the kernel's (convexity
// pieces and a bracketing solver on the distance form), so the two judge each other.
#pragma once
#include <vector>

#include "core/math.h"
#include "oracle/primitive_crossings.h"

namespace csgray::oracle {

// Every real root, t ascending; a tangent shows up as two equal (or nearly equal) crossings.
std::vector<LocalCrossing> torus_crossings(double minor, Vec3 o, Vec3 d);

// The closed solid: (|p|^2 + 1 - m^2)^2 <= 4 (x^2 + y^2), which for m <= 1 is the tube itself.
bool torus_contains(double minor, Vec3 p);

}  // namespace csgray::oracle
