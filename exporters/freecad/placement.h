// FreeCAD's Placement (a rotation and a position, no scale) and the splits of csgray's general
// affine maps into one: which leaves FreeCAD can hold as a parametric primitive, and with what
// dimensions. Pure math, no FreeCAD or OCCT types.
#pragma once
#include <array>

#include "core/math.h"

namespace csgray::exporters::freecad {

struct Placement {
    Vec3 position;
    std::array<double, 4> q{0, 0, 0, 1};  // x, y, z, w: FreeCAD's Q0..Q3, Q3 the scalar part
};

using Matrix3 = std::array<std::array<double, 3>, 3>;  // rows

// The unit quaternion of a proper rotation matrix (det +1).
std::array<double, 4> quaternion_of(const Matrix3& rotation);

// Angle (radians) and unit axis of the quaternion, FreeCAD's redundant A/Ox/Oy/Oz attributes.
void axis_angle(const std::array<double, 4>& q, double& angle, Vec3& axis);

// A = R * diag(d) with R a proper rotation, when A's columns are orthogonal to a relative 1e-9;
// d may be negative (a mirror), and at most d.x is made negative to keep det(R) = +1. False for
// a shear.
bool split_rotation_scale(const Affine& a, Matrix3& rotation, Vec3& d);

// Any invertible A maps the unit ball onto an ellipsoid: A A^T = R diag(radii^2) R^T (a Jacobi
// eigen-decomposition), R made proper by flipping an axis, which the ellipsoid does not see.
void ellipsoid_axes(const Affine& a, Matrix3& rotation, Vec3& radii);

// R applied to a vector.
Vec3 rotate(const Matrix3& rotation, Vec3 v);

}  // namespace csgray::exporters::freecad
