// OpenSCAD has no torus; users (and csgray's own .csg writer) make one as
// `rotate_extrude() translate([R, z]) circle(r)`. Recognising that exact shape turns it into
// the exact Torus primitive, so the smooth fidelity stays exact and a .csg round trip keeps a
// torus a torus. Anything else under rotate_extrude is left to openscad.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/math.h"
#include "importers/openscad/csg_arguments.h"
#include "importers/openscad/csg_parser.h"

namespace csgray::openscad {

// A statement below the rotate_extrude, with its depth (1 = a direct child).
struct NestedStatement {
    uint32_t depth = 0;
    Statement statement;
};

// More statements than this below a rotate_extrude cannot be the torus pattern.
inline constexpr size_t kTorusPatternMaxStatements = 3;

struct TorusShape {
    Affine local;        // the unit-major-radius torus about z -> the rotate_extrude's frame
    double minor = 0.25;  // tube radius over major radius, in (0, 1]
};

// The torus `extrude` makes from `body`, or nullopt when it is not exactly one full-turn
// sweep of one circle whose centre is off the axis by at least its radius (a spindle torus,
// a partial angle or any other profile is openscad's to evaluate). Nothing is reported:
// a statement that does not match is not an error here.
std::optional<TorusShape> match_torus(const Statement& extrude, const std::vector<NestedStatement>& body,
                                      const std::string& file);

}  // namespace csgray::openscad
