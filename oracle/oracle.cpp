#include "oracle/oracle.h"

#include <algorithm>
#include <cmath>

#include "core/flush_tolerance.h"
#include "core/tree.h"
#include "oracle/local_frame.h"
#include "oracle/membership.h"
#include "oracle/point_inside.h"
#include "oracle/primitive_crossings.h"

namespace csgray {

using oracle::LocalFrame;
using oracle::PrimitiveLine;

namespace {

// Stored geometry is float, computed here in double: genuine coincidences (shared faces,
// both triangles at a mesh edge) differ by far less than this, distinct surfaces by far more.
constexpr double kSameTimeRelative = 1e-12;

// The ray seen by every primitive, in each one's local frame.
struct SceneLine {
    std::vector<Vec3> origin, direction;  // local, per primitive
    std::vector<PrimitiveLine> lines;
    std::vector<Crossing> crossings;  // t > tmin, sorted by (t, primitive)
};

SceneLine intersect_all(const FlatScene& scene, const Ray& ray) {
    SceneLine s;
    size_t n = scene.primitives.size();
    s.origin.resize(n);
    s.direction.resize(n);
    s.lines.resize(n);
    for (uint32_t p = 0; p < n; ++p) {
        LocalFrame frame(scene.primitives[p]);
        s.origin[p] = frame.point(ray.origin);
        s.direction[p] = frame.vector(ray.direction);
        s.lines[p] = oracle::primitive_line(scene, p, s.origin[p], s.direction[p]);
        for (const oracle::LocalCrossing& c : s.lines[p].crossings)
            if (c.t > ray.tmin && std::isfinite(c.t))
                s.crossings.push_back({c.t, p, frame.normal_to_world(c.normal), c.enter});
    }
    std::stable_sort(s.crossings.begin(), s.crossings.end(),
                     [](const Crossing& a, const Crossing& b) {
                         return a.t < b.t || (a.t == b.t && a.primitive < b.primitive);
                     });
    return s;
}

struct Group {
    size_t begin, end;  // into SceneLine::crossings
};

}  // namespace

bool same_crossing_time(double a, double b) {
    return std::fabs(a - b) <= kSameTimeRelative * std::fmax(std::fabs(a), std::fabs(b));
}

std::vector<Crossing> oracle_crossings(const FlatScene& scene, const Ray& ray) {
    return intersect_all(scene, ray).crossings;
}

bool oracle_inside(const FlatScene& scene, Vec3 point) {
    if (scene.empty()) return false;
    std::vector<uint8_t> inside(scene.primitives.size());
    for (uint32_t p = 0; p < inside.size(); ++p) {
        LocalFrame frame(scene.primitives[p]);
        inside[p] = oracle::primitive_contains(scene, p, frame.point(point));
    }
    std::vector<uint8_t> scratch;
    return oracle::tree_contains(scene, inside, scratch);
}

RayHit oracle_trace(const FlatScene& scene, const Ray& ray) {
    RayHit miss;
    if (scene.empty()) return miss;
    SceneLine s = intersect_all(scene, ray);
    const std::vector<Crossing>& xs = s.crossings;
    if (xs.empty()) return miss;

    // Crossings at one t are one event: all their changes apply before the tree is evaluated,
    // or two boxes sharing a face would show a spurious exit and re-entry. "At one t" is within
    // the scene's flush tolerance (a world distance, so divided by |d| to compare t): faces of
    // different representations that the model means to coincide are stored and computed with
    // rounding. A cluster is chained: each crossing within the tolerance of the previous one,
    // of another primitive (like the tracers, which merge two operands' crossings, never one
    // solid's own: a sliver of one primitive is still a sliver).
    const double dir_len = length(ray.direction);
    const double flush_t = dir_len > 0 ? flush_tolerance(scene) / dir_len : 0.0;
    std::vector<Group> groups;
    for (size_t i = 0; i < xs.size();) {
        size_t j = i + 1;
        while (j < xs.size() && ((xs[j].primitive != xs[j - 1].primitive && xs[j].t - xs[j - 1].t <= flush_t) ||
                                  same_crossing_time(xs[j - 1].t, xs[j].t))) ++j;
        groups.push_back({i, j});
        i = j;
    }
    auto group_end_t = [&](size_t g) { return xs[groups[g].end - 1].t; };

    // A point strictly inside the stretch of ray after group g (g == groups.size() stands for
    // "before the first group"), where no primitive's membership is in doubt. Only meshes need
    // it: their membership is a parity, and a line through an edge or vertex crosses several
    // triangles at once, so counting the line's own crossings would miscount exactly there.
    // Tori use it too: a tangent gives two crossings at one t that must cancel.
    const size_t kBefore = groups.size();
    auto sample_t = [&](size_t g) {
        size_t next = g == kBefore ? 0 : g + 1;
        double lo = g == kBefore ? ray.tmin : group_end_t(g);
        if (next < groups.size()) {
            double hi = xs[groups[next].begin].t;
            return std::isfinite(lo) ? 0.5 * (lo + hi) : hi - std::fmax(1.0, std::fabs(hi));
        }
        return lo + std::fmax(1.0, std::fabs(lo));
    };
    auto inside_after = [&](uint32_t p, size_t g) -> uint8_t {
        const PrimitiveLine& line = s.lines[p];
        if (line.is_interval)
            return line.interval.contains_after(g == kBefore ? ray.tmin : group_end_t(g));
        if (line.crossings.empty()) return 0;  // the whole line misses the mesh or torus
        Vec3 at = s.origin[p] + s.direction[p] * sample_t(g);
        return oracle::primitive_contains(scene, p, at);
    };

    size_t n = scene.primitives.size();
    std::vector<uint8_t> inside(n), next(n), trial(n), step_before(n), probe(n), scratch;
    std::vector<uint32_t> changed;
    for (uint32_t p = 0; p < n; ++p) inside[p] = inside_after(p, kBefore);
    bool root = oracle::tree_contains(scene, inside, scratch);

    for (size_t g = 0; g < groups.size(); ++g) {
        next = inside;
        // A primitive's membership changes only at its own crossings.
        for (size_t i = groups[g].begin; i < groups[g].end; ++i)
            next[xs[i].primitive] = inside_after(xs[i].primitive, g);
        bool next_root = oracle::tree_contains(scene, next, scratch);
        if (next_root == root) {
            inside.swap(next);
            continue;
        }

        // The event is a surface. Its crossing is where the root's membership first changes
        // when the event's crossings are applied in t order, each primitive taking its
        // after-event membership at its first crossing in the event: for faces meant to be flush
        // the order is rounding and either is the same plane, and for distinct surfaces that
        // merely come close (a ray by an edge) it is the true order. Crossings at one t (within
        // 1e-12) apply together; where such a step flips the root and several primitives change in
        // it, the reported one explains the flip: the lowest index whose change alone flips the
        // root, else the lowest without whose change it would not flip (two primitives of an
        // intersection entered together), else the lowest.
        const Crossing* c = nullptr;
        uint32_t pick = 0;
        trial = inside;
        for (size_t i = groups[g].begin; i < groups[g].end && !c;) {
            size_t j = i + 1;
            while (j < groups[g].end && same_crossing_time(xs[j - 1].t, xs[j].t)) ++j;
            step_before = trial;
            changed.clear();
            for (size_t k = i; k < j; ++k) {
                uint32_t p = xs[k].primitive;
                if (trial[p] == next[p]) continue;
                trial[p] = next[p];
                changed.push_back(p);
            }
            if (!changed.empty() && oracle::tree_contains(scene, trial, scratch) != root) {
                std::sort(changed.begin(), changed.end());
                pick = changed.front();
                bool found = false;
                for (uint32_t p : changed) {
                    probe = step_before;
                    probe[p] = next[p];
                    if (oracle::tree_contains(scene, probe, scratch) != root) {
                        pick = p, found = true;
                        break;
                    }
                }
                for (size_t k = 0; !found && k < changed.size(); ++k) {
                    probe = trial;
                    probe[changed[k]] = step_before[changed[k]];
                    if (oracle::tree_contains(scene, probe, scratch) == root) pick = changed[k], found = true;
                }
                for (size_t k = i; k < j && !c; ++k)
                    if (xs[k].primitive == pick) c = &xs[k];
            }
            i = j;
        }
        if (!c) {  // unreachable: applying every change gives `next`, whose root differs
            inside.swap(next);
            root = next_root;
            continue;
        }
        RayHit hit;
        hit.t = c->t;
        hit.primitive = pick;
        hit.id = static_cast<int32_t>(scene.primitives[pick].info.y);
        // Out of the solid: the primitive's outward normal when the ray enters (or leaves) both
        // together; where they disagree (it leaves a difference's cutter and so enters the
        // solid) the solid lies outside the primitive, so out of the solid is into it. Decided by
        // membership, not by the sign of dot(n, d), which is unreliable at grazing angles.
        bool same_way = (next[pick] != 0) == next_root;
        hit.normal = same_way ? c->normal : -c->normal;
        return hit;
    }
    return miss;
}

}  // namespace csgray
