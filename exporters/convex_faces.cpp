#include "exporters/convex_faces.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace csgray::exporters {

namespace {

constexpr double kRelativeTolerance = 4e-6;  // geometry/polyhedron.cpp's kPlaneTolerance

// Merges vertices closer than `tol` (planes meeting in one corner give it several times),
// keeping the first of each in input order.
std::vector<Vec3> distinct(const std::vector<Vec3>& in, double tol) {
    std::vector<uint32_t> order(in.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return in[a].x < in[b].x; });
    std::vector<uint32_t> keeper(in.size());
    std::iota(keeper.begin(), keeper.end(), 0u);
    for (size_t i = 0; i < order.size(); ++i) {
        const uint32_t a = order[i];
        if (keeper[a] != a) continue;
        for (size_t j = i + 1; j < order.size() && in[order[j]].x - in[a].x <= tol; ++j) {
            const uint32_t b = order[j];
            if (keeper[b] == b && length(in[b] - in[a]) <= tol) keeper[b] = std::min(a, keeper[b]) == a ? a : keeper[b];
        }
    }
    std::vector<Vec3> out;
    for (uint32_t i = 0; i < in.size(); ++i)
        if (keeper[i] == i) out.push_back(in[i]);
    return out;
}

}  // namespace

PolygonSoup convex_faces(const ConvexPolyhedron& poly) {
    PolygonSoup soup;
    Box box;
    double max_abs = 0;
    for (const Vec3& v : poly.vertices) {
        box.expand(v);
        max_abs = std::max({max_abs, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    }
    const double tol = kRelativeTolerance * (box.diagonal() + max_abs);
    soup.points = distinct(poly.vertices, tol);
    std::vector<std::pair<double, uint32_t>> ring;
    std::vector<Vec3> seen_normals;
    for (const Plane& pl : poly.planes) {
        // The same plane twice would give the same face twice.
        bool repeated = false;
        for (const Vec3& n : seen_normals) repeated = repeated || dot(n, pl.normal) > 1 - 1e-12;
        ring.clear();
        Vec3 c;
        for (uint32_t i = 0; i < soup.points.size(); ++i)
            if (std::fabs(dot(pl.normal, soup.points[i]) - pl.offset) <= tol) ring.push_back({0, i}), c = c + soup.points[i];
        if (ring.size() < 3 || repeated) continue;
        seen_normals.push_back(pl.normal);
        c = c / double(ring.size());
        // An in-plane basis (u, w) with u x w = n: increasing angle is counter-clockwise from outside.
        const Vec3 n = pl.normal;
        const Vec3 a = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        const Vec3 u = normalize(cross(a, n));
        const Vec3 w = cross(n, u);
        for (auto& [angle, i] : ring) {
            const Vec3 d = soup.points[i] - c;
            angle = std::atan2(dot(d, w), dot(d, u));
        }
        std::sort(ring.begin(), ring.end());
        // Start at the lexicographically smallest corner: a choice made by the points alone, so
        // the same solid gives the same faces whatever order its vertices come in.
        const auto lowest = std::min_element(ring.begin(), ring.end(), [&](const auto& x, const auto& y) {
            const Vec3 &a = soup.points[x.second], &b = soup.points[y.second];
            return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
        });
        std::rotate(ring.begin(), lowest, ring.end());
        std::vector<uint32_t> face;
        for (const auto& r : ring) face.push_back(r.second);
        soup.faces.push_back(std::move(face));
    }
    return soup;
}

}  // namespace csgray::exporters
