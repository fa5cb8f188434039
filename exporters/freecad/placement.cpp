#include "exporters/freecad/placement.h"

#include <algorithm>
#include <cmath>

namespace csgray::exporters::freecad {

std::array<double, 4> quaternion_of(const Matrix3& r) {
    // Shepperd's method: divide by the largest of the four candidate squares, never by ~0.
    const double trace = r[0][0] + r[1][1] + r[2][2];
    std::array<double, 4> q;
    if (trace >= r[0][0] && trace >= r[1][1] && trace >= r[2][2]) {
        double s = 2 * std::sqrt(std::max(0.0, 1 + trace));
        q = {(r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, s / 4};
    } else if (r[0][0] >= r[1][1] && r[0][0] >= r[2][2]) {
        double s = 2 * std::sqrt(std::max(0.0, 1 + r[0][0] - r[1][1] - r[2][2]));
        q = {s / 4, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s, (r[2][1] - r[1][2]) / s};
    } else if (r[1][1] >= r[2][2]) {
        double s = 2 * std::sqrt(std::max(0.0, 1 - r[0][0] + r[1][1] - r[2][2]));
        q = {(r[0][1] + r[1][0]) / s, s / 4, (r[1][2] + r[2][1]) / s, (r[0][2] - r[2][0]) / s};
    } else {
        double s = 2 * std::sqrt(std::max(0.0, 1 - r[0][0] - r[1][1] + r[2][2]));
        q = {(r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, s / 4, (r[1][0] - r[0][1]) / s};
    }
    if (q[3] < 0)
        for (double& c : q) c = -c;  // one of the two equal quaternions, as FreeCAD prints them
    double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& c : q) c /= n;
    return q;
}

void axis_angle(const std::array<double, 4>& q, double& angle, Vec3& axis) {
    double s = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    angle = 2 * std::atan2(s, q[3]);
    axis = s > 0 ? Vec3{q[0] / s, q[1] / s, q[2] / s} : Vec3{0, 0, 1};
}

Vec3 rotate(const Matrix3& r, Vec3 v) {
    return {r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z, r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
            r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z};
}

namespace {

Vec3 column(const Affine& a, int j) { return {a.m[0][j], a.m[1][j], a.m[2][j]}; }

double det3(const Matrix3& r) {
    return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
           r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}

}  // namespace

bool split_rotation_scale(const Affine& a, Matrix3& rotation, Vec3& d) {
    Vec3 c[3] = {column(a, 0), column(a, 1), column(a, 2)};
    for (int j = 0; j < 3; ++j) {
        d[j] = length(c[j]);
        if (!(d[j] > 0)) return false;
    }
    constexpr double kTol = 1e-9;
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (std::fabs(dot(c[i], c[j])) > kTol * d[i] * d[j]) return false;
    for (int j = 0; j < 3; ++j) {
        Vec3 u = c[j] / d[j];
        rotation[0][j] = u.x, rotation[1][j] = u.y, rotation[2][j] = u.z;
    }
    if (det3(rotation) < 0) {
        d.x = -d.x;
        for (int i = 0; i < 3; ++i) rotation[i][0] = -rotation[i][0];
    }
    return true;
}

void ellipsoid_axes(const Affine& a, Matrix3& rotation, Vec3& radii) {
    // S = A A^T, symmetric positive definite; cyclic Jacobi rotations diagonalize it.
    double s[3][3], v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s[i][j] = a.m[i][0] * a.m[j][0] + a.m[i][1] * a.m[j][1] + a.m[i][2] * a.m[j][2];
    for (int sweep = 0; sweep < 64; ++sweep) {
        double off = std::fabs(s[0][1]) + std::fabs(s[0][2]) + std::fabs(s[1][2]);
        double diag = std::fabs(s[0][0]) + std::fabs(s[1][1]) + std::fabs(s[2][2]);
        if (off <= 1e-300 || off <= 1e-17 * diag) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (s[p][q] == 0) continue;
                double theta = (s[q][q] - s[p][p]) / (2 * s[p][q]);
                double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
                double c = 1 / std::sqrt(t * t + 1), sn = t * c;
                for (int k = 0; k < 3; ++k) {  // S <- S J
                    double kp = s[k][p], kq = s[k][q];
                    s[k][p] = c * kp - sn * kq, s[k][q] = sn * kp + c * kq;
                }
                for (int k = 0; k < 3; ++k) {  // S <- J^T S
                    double pk = s[p][k], qk = s[q][k];
                    s[p][k] = c * pk - sn * qk, s[q][k] = sn * pk + c * qk;
                }
                for (int k = 0; k < 3; ++k) {  // V <- V J
                    double kp = v[k][p], kq = v[k][q];
                    v[k][p] = c * kp - sn * kq, v[k][q] = sn * kp + c * kq;
                }
            }
    }
    for (int j = 0; j < 3; ++j) {
        radii[j] = std::sqrt(std::max(0.0, s[j][j]));
        for (int i = 0; i < 3; ++i) rotation[i][j] = v[i][j];
    }
    if (det3(rotation) < 0)
        for (int i = 0; i < 3; ++i) rotation[i][0] = -rotation[i][0];
}

}  // namespace csgray::exporters::freecad
