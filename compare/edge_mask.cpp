#include "compare/edge_mask.h"

#include <cmath>

#include "core/render_frame.h"

namespace csgray::compare {

namespace {

bool is_hit(const Frame& f, size_t i) { return std::isfinite(f.depth[i]); }

bool discontinuous(const Frame& f, const std::vector<Vec3>& points, size_t i, size_t j, double slope,
                   double cos_crease) {
    bool hi = is_hit(f, i), hj = is_hit(f, j);
    if (hi != hj) return true;
    if (!hi) return false;
    if (dot(f.normal[i], f.normal[j]) < cos_crease) return true;
    Vec3 d = points[j] - points[i];
    double len = length(d);
    // Both ends' tangent planes: the step must look like one from either side.
    return std::fabs(dot(f.normal[i], d)) > slope * len && std::fabs(dot(f.normal[j], d)) > slope * len;
}

// Pixels within `radius` (Chebyshev distance) of a set pixel, in two separable passes.
std::vector<uint8_t> dilate(const std::vector<uint8_t>& m, int w, int h, int radius) {
    std::vector<uint8_t> rows(m.size(), 0), out(m.size(), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!m[size_t(y) * w + x]) continue;
            for (int dx = -radius; dx <= radius; ++dx)
                if (x + dx >= 0 && x + dx < w) rows[size_t(y) * w + x + dx] = 1;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!rows[size_t(y) * w + x]) continue;
            for (int dy = -radius; dy <= radius; ++dy)
                if (y + dy >= 0 && y + dy < h) out[size_t(y + dy) * w + x] = 1;
        }
    return out;
}

}  // namespace

std::vector<uint8_t> edge_pixels(const Frame& f, const Camera& camera, const EdgeCriteria& c) {
    const int w = f.width, h = f.height;
    std::vector<uint8_t> edge(size_t(w) * h, 0);
    std::vector<Vec3> points(edge.size());
    const PrimaryRays rays(camera, w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            size_t i = size_t(y) * w + x;
            if (!is_hit(f, i)) continue;
            Ray r = rays(x, y);
            points[i] = r.origin + r.direction * double(f.depth[i]);
        }
    const double cos_crease = std::cos(c.crease_degrees * 3.14159265358979323846 / 180.0);
    // Each unordered neighbour pair once (right, down, and both diagonals down); both ends marked.
    const int offsets[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (const auto& o : offsets) {
                int nx = x + o[0], ny = y + o[1];
                if (nx < 0 || nx >= w || ny >= h) continue;
                size_t i = size_t(y) * w + x, j = size_t(ny) * w + nx;
                if (discontinuous(f, points, i, j, c.step_slope, cos_crease)) edge[i] = edge[j] = 1;
            }
    return edge;
}

std::vector<uint8_t> shared_edge_mask(const Frame& a, const Frame& b, const Camera& camera, const EdgeCriteria& c) {
    std::vector<uint8_t> ea = dilate(edge_pixels(a, camera, c), a.width, a.height, c.radius);
    std::vector<uint8_t> eb = dilate(edge_pixels(b, camera, c), b.width, b.height, c.radius);
    for (size_t i = 0; i < ea.size(); ++i) ea[i] = ea[i] && eb[i];
    return ea;
}

}  // namespace csgray::compare
