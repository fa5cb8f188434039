#include "ground_truth/mesh_volume.h"

#include <cmath>

namespace csgray::ground_truth {

namespace {

struct DD {
    double hi = 0, lo = 0;
};

DD two_sum(double a, double b) {
    const double s = a + b, bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}

DD two_prod(double a, double b) {
    const double p = a * b;
    return {p, std::fma(a, b, -p)};
}

DD add(DD a, DD b) {
    DD s = two_sum(a.hi, b.hi);
    s.lo += a.lo + b.lo;
    return two_sum(s.hi, s.lo);
}

DD mul(DD a, double b) {
    DD p = two_prod(a.hi, b);
    p.lo += a.lo * b;
    return two_sum(p.hi, p.lo);
}

}  // namespace

double accurate_volume(const TriangleMesh& m) {
    DD sum;
    for (const auto& t : m.triangles) {
        const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
        // a . (b x c)
        sum = add(sum, mul(two_prod(b.y, c.z), a.x));
        sum = add(sum, mul(two_prod(-b.z, c.y), a.x));
        sum = add(sum, mul(two_prod(b.z, c.x), a.y));
        sum = add(sum, mul(two_prod(-b.x, c.z), a.y));
        sum = add(sum, mul(two_prod(b.x, c.y), a.z));
        sum = add(sum, mul(two_prod(-b.y, c.x), a.z));
    }
    return (sum.hi + sum.lo) / 6;
}

}  // namespace csgray::ground_truth
