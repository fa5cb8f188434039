#include "geometry/shapes_2d.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace csgray::geometry {

namespace {

constexpr double kSqrt1_2 = 0.70710678118654752440;
constexpr double kSqrt3_4 = 0.86602540378443859659;
constexpr double kDegToRad = 0.017453292519943295769;
// Beyond this, reducing to one turn loses every bit of the angle (OpenSCAD's TRIG_HUGE_VAL).
constexpr double kTrigHuge = double(1L << 26) * 360.0 * double(1L << 26);

// Into [0, 360) by whole turns; false for NaN, infinities and angles too large to reduce.
bool reduce_turns(double& x) {
    if (x < 360.0 && x >= 0.0) return true;
    if (!(x < kTrigHuge && x > -kTrigHuge)) return false;
    x -= 360.0 * std::floor(x / 360.0);
    return true;
}

std::string number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

double openscad_sin_degrees(double x) {
    if (!reduce_turns(x)) return std::numeric_limits<double>::quiet_NaN();
    const bool oppose = x >= 180.0;
    if (oppose) x -= 180.0;
    if (x > 90.0) x = 180.0 - x;
    if (x < 45.0)
        x = x == 30.0 ? 0.5 : std::sin(x * kDegToRad);
    else if (x == 45.0)
        x = kSqrt1_2;
    else if (x == 60.0)
        x = kSqrt3_4;
    else
        x = std::cos((90.0 - x) * kDegToRad);
    return oppose ? -x : x;
}

double openscad_cos_degrees(double x) {
    if (!reduce_turns(x)) return std::numeric_limits<double>::quiet_NaN();
    bool oppose = x >= 180.0;
    if (oppose) x -= 180.0;
    if (x > 90.0) {
        x = 180.0 - x;
        oppose = !oppose;
    }
    if (x > 45.0)
        x = x == 60.0 ? 0.5 : std::sin((90.0 - x) * kDegToRad);
    else if (x == 45.0)
        x = kSqrt1_2;
    else if (x == 30.0)
        x = kSqrt3_4;
    else
        x = std::cos(x * kDegToRad);
    return oppose ? -x : x;
}

Polygon2d square_2d(Vec2 size, bool center) {
    Polygon2d p;
    p.sanitized = true;
    const double x = size.x, y = size.y;
    if (!(x > 0 && y > 0 && !std::isinf(x) && !std::isinf(y))) return p;
    Vec2 v1{0, 0}, v2{x, y};
    if (center) {
        v1 = {v1.x - x / 2, v1.y - y / 2};
        v2 = {v2.x - x / 2, v2.y - y / 2};
    }
    p.outlines.push_back(Outline2d{{v1, {v2.x, v1.y}, v2, {v1.x, v2.y}}});
    return p;
}

Polygon2d circle_2d(double r, int fragments) {
    Polygon2d p;
    p.sanitized = true;
    if (!(r > 0 && !std::isinf(r)) || fragments < 1 || fragments > kMaxCirclePoints) return p;
    Outline2d o;
    o.points.resize(size_t(fragments));
    for (int i = 0; i < fragments; ++i) {
        const double phi = (360.0 * i) / fragments;
        o.points[size_t(i)] = {r * openscad_cos_degrees(phi), r * openscad_sin_degrees(phi)};
    }
    p.outlines.push_back(std::move(o));
    return p;
}

Status polygon_2d(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& paths, Polygon2d& out,
                  Diagnostics* warnings) {
    out = Polygon2d{};
    for (size_t i = 0; i < points.size(); ++i)
        if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
            return Status::error({}, "Unable to convert points[" + std::to_string(i) + "] = [" +
                                         number_text(points[i].x) + ", " + number_text(points[i].y) +
                                         "] to a vec2 of numbers");
    if (paths.empty()) {
        if (points.size() > 2) out.outlines.push_back(Outline2d{points});
        return Status::success();
    }
    for (size_t p = 0; p < paths.size(); ++p) {
        Outline2d o;
        o.points.reserve(paths[p].size());
        for (size_t k = 0; k < paths[p].size(); ++k) {
            const int idx = paths[p][k];
            if (idx >= 0 && size_t(idx) < points.size()) {
                o.points.push_back(points[size_t(idx)]);
            } else if (warnings) {
                // OpenSCAD prints the index as the unsigned it converted it to.
                warnings->push_back(Diagnostic::warning(
                    {}, "Point index " + std::to_string(unsigned(idx)) + " is out of bounds (from paths[" +
                            std::to_string(p) + "][" + std::to_string(k) + "])"));
            }
        }
        out.outlines.push_back(std::move(o));
    }
    return Status::success();
}

}  // namespace csgray::geometry
