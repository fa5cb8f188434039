#include "compare/heat_map.h"

#include <algorithm>
#include <cmath>

namespace csgray::compare {

namespace {

constexpr Rgb8 kWhite{255, 255, 255};

Frame blank(const PairDiff& d) {
    Frame f;
    f.resize(d.width, d.height);
    std::fill(f.color.begin(), f.color.end(), kWhite);
    return f;
}

Rgb8 mix(Rgb8 c, Rgb8 with, double t) {
    auto m = [t](uint8_t x, uint8_t y) { return uint8_t(std::lround(x + (double(y) - x) * t)); };
    return {m(c.r, with.r), m(c.g, with.g), m(c.b, with.b)};
}

Rgb8 grey_of(Rgb8 c) {
    uint8_t l = uint8_t((c.r * 30 + c.g * 59 + c.b * 11) / 100);
    uint8_t v = uint8_t(120 + l * 100 / 255);  // kept light so the colored errors stand out
    return {v, v, v};
}

// t in [0,1] -> blue, cyan, green, yellow, red.
Rgb8 ramp(double t) {
    static const Rgb8 stops[] = {{40, 60, 200}, {40, 190, 220}, {60, 190, 70}, {240, 220, 40}, {220, 40, 30}};
    t = std::clamp(t, 0.0, 1.0) * 4;
    int i = std::min(3, int(t));
    return mix(stops[i], stops[i + 1], t - i);
}

double log_position(double value, double lo, double hi) {
    if (!(value > 0)) return 0;
    return (std::log10(value) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
}

Rgb8 fade_if_edge(const PairDiff& d, size_t i, Rgb8 c) { return d.edge[i] ? mix(c, kWhite, 0.65) : c; }

}  // namespace

Frame hit_heat_map(const PairDiff& d, const Frame& a, const Frame& b) {
    Frame f = blank(d);
    for (size_t i = 0; i < f.color.size(); ++i) {
        bool ha = std::isfinite(a.depth[i]), hb = std::isfinite(b.depth[i]);
        Rgb8 c = kWhite;
        if (ha && hb) c = grey_of(a.color[i]);
        else if (ha) c = {220, 30, 30};
        else if (hb) c = {30, 70, 220};
        f.color[i] = fade_if_edge(d, i, c);
    }
    return f;
}

Frame depth_heat_map(const PairDiff& d, double limit) {
    Frame f = blank(d);
    for (size_t i = 0; i < f.color.size(); ++i) {
        if (std::isnan(d.depth_error[i])) continue;
        double e = d.depth_error[i];
        Rgb8 c = ramp(log_position(std::max(e, 1e-8), 1e-8, 1e-1));
        if (e > limit) c = mix(c, Rgb8{120, 0, 0}, 0.35);
        f.color[i] = fade_if_edge(d, i, c);
    }
    return f;
}

Frame normal_heat_map(const PairDiff& d) {
    Frame f = blank(d);
    for (size_t i = 0; i < f.color.size(); ++i) {
        if (std::isnan(d.normal_error[i])) continue;
        f.color[i] = fade_if_edge(d, i, ramp(log_position(std::max(double(d.normal_error[i]), 1e-4), 1e-4, 30)));
    }
    return f;
}

Frame id_heat_map(const PairDiff& d, const Frame& a) {
    Frame f = blank(d);
    for (size_t i = 0; i < f.color.size(); ++i) {
        switch (d.id_class[i]) {
            case IdClass::NotCompared: break;
            case IdClass::Agree: f.color[i] = grey_of(a.color[i]); break;
            case IdClass::Coincident: f.color[i] = {240, 200, 30}; break;
            case IdClass::Wrong: f.color[i] = {220, 30, 30}; break;
        }
    }
    return f;
}

}  // namespace csgray::compare
