#include "compare/frame_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace csgray::compare {

namespace {

std::string percent(double fraction) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4g%%", fraction * 100);
    return buf;
}

double fraction(size_t part, size_t whole) { return whole ? double(part) / double(whole) : 0.0; }

void judge(const PairTolerance& t, PairDiff& d) {
    size_t judged = d.pixels - d.edge_pixels;
    if (fraction(d.hit_mismatch_judged, judged) > t.max_hit_mismatch)
        d.violations.push_back(std::to_string(d.hit_mismatch_judged) + " pixels hit in one frame only (" +
                               percent(fraction(d.hit_mismatch_judged, judged)) + " > " +
                               percent(t.max_hit_mismatch) + ")");
    if (fraction(d.depth_outliers, d.both_hit_judged) > t.max_depth_outliers) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "depth error above %.3g of the diagonal on ", t.depth_limit);
        d.violations.push_back(buf + std::to_string(d.depth_outliers) + " pixels (" +
                               percent(fraction(d.depth_outliers, d.both_hit_judged)) + " > " +
                               percent(t.max_depth_outliers) + ")");
    }
    if (t.normal_limit_degrees >= 0 && fraction(d.normal_outliers, d.both_hit_judged) > t.max_normal_outliers) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "normals more than %.3g degrees apart on ", t.normal_limit_degrees);
        d.violations.push_back(buf + std::to_string(d.normal_outliers) + " pixels (" +
                               percent(fraction(d.normal_outliers, d.both_hit_judged)) + " > " +
                               percent(t.max_normal_outliers) + ")");
    }
    if (t.max_wrong_ids >= 0 && fraction(d.ids_wrong, d.ids_compared) > t.max_wrong_ids)
        d.violations.push_back(std::to_string(d.ids_wrong) + " pixels with different ids and no coincident face (" +
                               percent(fraction(d.ids_wrong, d.ids_compared)) + " > " + percent(t.max_wrong_ids) +
                               ")");
}

}  // namespace

Distribution summarize(std::vector<double>& v) {
    Distribution d;
    d.count = v.size();
    if (v.empty()) return d;
    // Nearest rank: the smallest value with at least q of the values at or below it.
    auto rank = [&](double q) {
        size_t k = size_t(std::ceil(q * double(v.size())));
        k = std::min(v.size() - 1, k > 0 ? k - 1 : 0);
        std::nth_element(v.begin(), v.begin() + long(k), v.end());
        return v[k];
    };
    d.median = rank(0.5);
    d.p99 = rank(0.99);
    d.max = *std::max_element(v.begin(), v.end());
    return d;
}

PairDiff diff_frames(const Frame& a, const Frame& b, const DiffOptions& o, const PairTolerance& t) {
    PairDiff d;
    d.width = a.width;
    d.height = a.height;
    d.pixels = size_t(a.width) * a.height;
    d.edge = shared_edge_mask(a, b, o.camera, o.edges);
    d.depth_error.assign(d.pixels, NAN);
    d.normal_error.assign(d.pixels, NAN);
    d.id_class.assign(d.pixels, IdClass::NotCompared);
    std::vector<double> depths, normals;
    const double diag = o.diagonal > 0 ? o.diagonal : 1.0;
    for (size_t i = 0; i < d.pixels; ++i) {
        bool ha = std::isfinite(a.depth[i]), hb = std::isfinite(b.depth[i]);
        bool edge = d.edge[i];
        d.edge_pixels += edge;
        d.hits_a += ha;
        d.hits_b += hb;
        if (ha != hb) {
            (edge ? d.hit_mismatch_edge : d.hit_mismatch_judged)++;
            continue;
        }
        if (!ha) continue;
        double de = std::fabs(double(a.depth[i]) - double(b.depth[i])) / diag;
        double c = std::clamp(dot(a.normal[i], b.normal[i]), -1.0, 1.0);
        double ne = std::acos(c) * 180.0 / 3.14159265358979323846;
        d.depth_error[i] = float(de);
        d.normal_error[i] = float(ne);
        if (!edge) {
            ++d.both_hit_judged;
            depths.push_back(de);
            normals.push_back(ne);
            d.depth_outliers += de > t.depth_limit;
            d.normal_outliers += t.normal_limit_degrees >= 0 && ne > t.normal_limit_degrees;
        }
        if (!o.compare_ids || edge) continue;
        ++d.ids_compared;
        IdClass k = IdClass::Agree;
        if (a.id[i] != b.id[i]) {
            int px = int(i % size_t(a.width)), py = int(i / size_t(a.width));
            k = o.coincident && o.coincident(px, py, a.id[i], b.id[i], double(a.depth[i])) ? IdClass::Coincident
                                                                                             : IdClass::Wrong;
        }
        d.id_class[i] = k;
        d.ids_agree += k == IdClass::Agree;
        d.ids_coincident += k == IdClass::Coincident;
        d.ids_wrong += k == IdClass::Wrong;
    }
    d.depth = summarize(depths);
    d.normal = summarize(normals);
    judge(t, d);
    return d;
}

}  // namespace csgray::compare
