// Plain double-precision value types shared by every component (no dependencies).
#pragma once
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numbers>

namespace csgray {

struct Vec3 {
    double x = 0, y = 0, z = 0;
    constexpr double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator*(double s, Vec3 a) { return a * s; }
constexpr Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalize(Vec3 a) { return a / length(a); }
// Plain comparisons, not fmin/fmax: boxes never hold NaN, and these inline into the tight loops
// of bounds and BVH builds over millions of primitives.
inline Vec3 min(Vec3 a, Vec3 b) { return {a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z}; }
inline Vec3 max(Vec3 a, Vec3 b) { return {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z}; }
inline bool is_finite(Vec3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

constexpr uint32_t kNoIndex = 0xffffffffu;  // "no node / primitive"
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// An empty box has min > max; merging with it is the identity.
struct Box {
    Vec3 min{kInfinity, kInfinity, kInfinity};
    Vec3 max{-kInfinity, -kInfinity, -kInfinity};

    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    Vec3 center() const { return (min + max) * 0.5; }
    Vec3 extent() const { return empty() ? Vec3{} : max - min; }
    double diagonal() const { return length(extent()); }
    double surface_area() const {
        Vec3 e = extent();
        return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
    void expand(Vec3 p) { min = csgray::min(min, p); max = csgray::max(max, p); }
    // Corner c (0 to 7): bit 0 takes max.x, bit 1 max.y, bit 2 max.z, else the min's.
    Vec3 corner(int c) const { return {c & 1 ? max.x : min.x, c & 2 ? max.y : min.y, c & 4 ? max.z : min.z}; }
};

inline constexpr Box kUnitBox{{0, 0, 0}, {1, 1, 1}};

inline Box merge(const Box& a, const Box& b) { return {min(a.min, b.min), max(a.max, b.max)}; }
inline Box overlap(const Box& a, const Box& b) {
    Box o{max(a.min, b.min), min(a.max, b.max)};
    return o.empty() ? Box{} : o;
}

// Affine map x -> A x + t, stored as 3 rows of [A | t]. OpenSCAD's multmatrix allows any
// invertible A (non-uniform scale, shear, mirror), so nothing here assumes orthogonality.
struct Affine {
    std::array<std::array<double, 4>, 3> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};

    Vec3 point(Vec3 p) const {
        return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
                m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
                m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
    }
    Vec3 vector(Vec3 v) const {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
                m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
    double determinant() const {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    }
    bool finite() const {
        for (const auto& row : m)
            for (double v : row)
                if (!std::isfinite(v)) return false;
        return true;
    }
    static Affine translation(Vec3 t) {
        Affine a;
        a.m[0][3] = t.x, a.m[1][3] = t.y, a.m[2][3] = t.z;
        return a;
    }
    static Affine scaling(Vec3 s) {
        Affine a;
        a.m[0][0] = s.x, a.m[1][1] = s.y, a.m[2][2] = s.z;
        return a;
    }
};

// The box around b's image under a: the box of its eight corners, mapped.
inline Box transformed(const Affine& a, const Box& b) {
    Box out;
    for (int c = 0; c < 8; ++c) out.expand(a.point(b.corner(c)));
    return out;
}

// Whether the map keeps volume: |det| against the product of the row lengths (Hadamard's bound),
// a scale-free ratio, so a 1e6 x 1e-3 x 1e-3 box counts as solid and a squashed one does not.
inline bool is_invertible(const Affine& a) {
    if (!a.finite()) return false;
    double det = a.determinant();
    double rows = 1;
    for (int i = 0; i < 3; ++i) rows *= std::sqrt(a.m[i][0] * a.m[i][0] + a.m[i][1] * a.m[i][1] + a.m[i][2] * a.m[i][2]);
    return std::isfinite(det) && std::isfinite(rows) && std::fabs(det) > 1e-14 * rows;
}

// (a * b)(x) = a(b(x))
inline Affine operator*(const Affine& a, const Affine& b) {
    Affine r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = (j == 3) ? a.m[i][3] : 0.0;
            for (int k = 0; k < 3; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

// Caller checks determinant() first; a singular matrix has no inverse.
inline Affine inverse(const Affine& a) {
    const auto& m = a.m;
    double det = a.determinant();
    double id = 1.0 / det;
    Affine r;
    r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * id;
    r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * id;
    r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * id;
    r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * id;
    r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * id;
    r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * id;
    r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * id;
    r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * id;
    r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * id;
    for (int i = 0; i < 3; ++i)
        r.m[i][3] = -(r.m[i][0] * m[0][3] + r.m[i][1] * m[1][3] + r.m[i][2] * m[2][3]);
    return r;
}

}  // namespace csgray
