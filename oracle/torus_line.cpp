#include "oracle/torus_line.h"

#include <algorithm>
#include <cmath>

namespace csgray::oracle {

namespace {

// The quartic along p(u) = c + u e evaluated from the point itself, not from coefficients, so
// Newton's polish is as accurate as the double evaluation of the surface.
struct QuarticOnLine {
    Vec3 c, e;
    double m2;

    double value(double u) const {
        Vec3 p = c + e * u;
        double a = dot(p, p) + 1 - m2;
        return a * a - 4 * (p.x * p.x + p.y * p.y);
    }
    double slope(double u) const {
        Vec3 p = c + e * u;
        double a = dot(p, p) + 1 - m2;
        return 4 * a * dot(p, e) - 8 * (p.x * e.x + p.y * e.y);
    }
};

// The largest real root of y^3 + a y^2 + b y + c0, by Cardano or, with three real roots, by
// the trigonometric form, then Newton on the cubic.
double largest_cubic_root(double a, double b, double c0) {
    double p = b - a * a / 3, q = 2 * a * a * a / 27 - a * b / 3 + c0;
    double disc = q * q / 4 + p * p * p / 27;
    double x;
    if (disc >= 0) {
        double sq = std::sqrt(disc);
        // The larger-magnitude cube root first; the other from u v = -p/3, free of cancellation.
        double u = std::cbrt(-q / 2 + (q <= 0 ? sq : -sq));
        x = u != 0 ? u - p / (3 * u) : 0;
    } else {
        double r = std::sqrt(-p / 3);
        double arg = std::clamp(-q / (2 * r * r * r), -1.0, 1.0);
        x = 2 * r * std::cos(std::acos(arg) / 3);
    }
    double y = x - a / 3;
    for (int i = 0; i < 4; ++i) {
        double f = ((y + a) * y + b) * y + c0, df = (3 * y + 2 * a) * y + b;
        if (df == 0) break;
        double next = y - f / df;
        if (!(std::fabs(((next + a) * next + b) * next + c0) < std::fabs(f))) break;
        y = next;
    }
    return y;
}

// Real roots of u^2 + B u + C (cancellation-free), appended to out.
void quadratic_real_roots(double B, double C, std::vector<double>& out) {
    double disc = B * B - 4 * C;
    if (disc < 0) return;
    double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
    if (q == 0) {
        out.push_back(0);
        out.push_back(0);
        return;
    }
    out.push_back(q);
    out.push_back(C / q);
}

}  // namespace

std::vector<LocalCrossing> torus_crossings(double minor, Vec3 o, Vec3 d) {
    std::vector<LocalCrossing> out;
    double dd = dot(d, d);
    if (!(dd > 0)) return out;
    double len = std::sqrt(dd);
    Vec3 e = d / len;
    // From the line's point nearest the centre the quartic's coefficients are of order one and
    // its cubic term vanishes: u^4 + P u^2 + Q u + R.
    double tc = -dot(o, d) / dd;
    Vec3 c = o + d * tc;
    double m2 = minor * minor;
    if (dot(c, c) > (1 + minor) * (1 + minor) * (1 + 1e-9)) return out;  // beyond the bounding sphere
    double k = dot(c, c) + 1 - m2;
    double alpha = e.x * e.x + e.y * e.y, beta = c.x * e.x + c.y * e.y, gamma = c.x * c.x + c.y * c.y;
    double P = 2 * k - 4 * alpha, Q = -8 * beta, R = k * k - 4 * gamma;

    std::vector<double> roots;
    if (std::fabs(Q) <= 1e-14 * (1 + std::fabs(P) + std::fabs(R))) {
        // Biquadratic: u^2 = z for the roots z >= 0 of z^2 + P z + R.
        std::vector<double> zs;
        quadratic_real_roots(P, R, zs);
        for (double z : zs)
            if (z >= 0) roots.push_back(std::sqrt(z)), roots.push_back(-std::sqrt(z));
    } else {
        // Ferrari: (u^2 + y)^2 = (2y - P) u^2 - Q u + y^2 - R is a perfect square for y a root of
        // the resolvent cubic; its largest root has 2y - P > 0 whenever Q != 0.
        double y = largest_cubic_root(-P / 2, -R, P * R / 2 - Q * Q / 8);
        double s2 = 2 * y - P, h2 = y * y - R;  // the square is (s u - h)^2 with h = Q / (2 s), h^2 = y^2 - R
        if (s2 > 0) {
            // Whichever of the two forms of h cancels less: 2y - P loses digits when s is small
            // (a line nearly parallel to the axis), y^2 - R when h is.
            double s = std::sqrt(s2);
            double h = s2 * std::fabs(y) >= std::fabs(h2) ? Q / (2 * s) : std::copysign(std::sqrt(std::fmax(h2, 0.0)), Q);
            quadratic_real_roots(-s, y + h, roots);
            quadratic_real_roots(s, y - h, roots);
        }
    }

    QuarticOnLine f{c, e, m2};
    for (double& u : roots) {
        for (int i = 0; i < 8; ++i) {
            double fu = f.value(u), df = f.slope(u);
            if (fu == 0 || df == 0) break;
            double next = u - fu / df;
            if (!(std::fabs(f.value(next)) < std::fabs(fu))) break;
            u = next;
        }
    }
    // A root of the closed form that the polish could not bring to the surface is rounding
    // (the resolvent's error), not a crossing: the residual must be at rounding level of the
    // quartic's terms.
    const double scale = k * k + 4 * gamma + 1;
    roots.erase(std::remove_if(roots.begin(), roots.end(), [&](double u) { return !(std::fabs(f.value(u)) <= 1e-10 * scale); }),
                roots.end());
    std::sort(roots.begin(), roots.end());
    for (double u : roots) {
        Vec3 p = c + e * u;
        double a = dot(p, p) + 1 - m2;
        // The gradient of the quartic, quartered: outward where the surface is smooth.
        Vec3 n{p.x * (a - 2), p.y * (a - 2), p.z * a};
        out.push_back({tc + u / len, n, f.slope(u) < 0});
    }
    return out;
}

bool torus_contains(double minor, Vec3 p) {
    double a = dot(p, p) + 1 - minor * minor;
    return a * a <= 4 * (p.x * p.x + p.y * p.y);
}

}  // namespace csgray::oracle
