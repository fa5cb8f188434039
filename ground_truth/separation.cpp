#include "ground_truth/separation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace csgray::ground_truth {

std::vector<Vec3> separation_directions(const Tree& tree, size_t limit) {
    std::vector<Vec3> dirs{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    auto add = [&](Vec3 d) {
        const double len = length(d);
        if (!(len > 0) || !std::isfinite(len) || dirs.size() >= limit) return;
        d = d / len;
        for (const Vec3& e : dirs)
            if (std::fabs(dot(d, e)) > 1 - 1e-9) return;
        dirs.push_back(d);
    };
    for (const Primitive& p : tree.primitives) {
        if (dirs.size() >= limit) break;
        add(p.transform.vector({1, 0, 0}));
        add(p.transform.vector({0, 1, 0}));
        add(p.transform.vector({0, 0, 1}));
    }
    return dirs;
}

Extent extent_of(const std::vector<Vec3>& points, const std::vector<Vec3>& directions) {
    Extent e;
    e.lo.assign(directions.size(), std::numeric_limits<double>::infinity());
    e.hi.assign(directions.size(), -std::numeric_limits<double>::infinity());
    for (const Vec3& p : points) {
        e.scale = std::max({e.scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
        for (size_t i = 0; i < directions.size(); ++i) {
            const double t = dot(p, directions[i]);
            e.lo[i] = std::min(e.lo[i], t);
            e.hi[i] = std::max(e.hi[i], t);
        }
    }
    return e;
}

bool separated(const Extent& a, const Extent& b) {
    if (a.lo.size() != b.lo.size()) return false;
    for (size_t i = 0; i < a.lo.size(); ++i) {
        if (!(a.lo[i] <= a.hi[i]) || !(b.lo[i] <= b.hi[i])) return false;  // no corners: not judged
        // The projections carry the corners' rounding and the dot product's; 1e-9 of the scale
        // is far above both and far below any gap a model means.
        const double tol = 1e-9 * std::max(a.scale, b.scale);
        if (a.hi[i] + tol < b.lo[i] || b.hi[i] + tol < a.lo[i]) return true;
    }
    return false;
}

}  // namespace csgray::ground_truth
