#include "gpu_renderer/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace csgray::viewer {

namespace {
double rad(double deg) { return deg * kPi / 180.0; }
}  // namespace

Vec3 OrbitCamera::toward_eye() const {
    // The same formula as fit_camera: rotate about x by the tilt, then about z by the azimuth.
    double rx = rad(tilt_), rz = rad(azimuth_);
    return {std::sin(rz) * std::sin(rx), -std::cos(rz) * std::sin(rx), std::cos(rx)};
}

Vec3 OrbitCamera::up() const {
    // Minus the derivative of toward_eye by the tilt: orthogonal to the view at every tilt, so the
    // camera never degenerates looking straight down and rotates past the pole like OpenSCAD's.
    double rx = rad(tilt_), rz = rad(azimuth_);
    return {-std::sin(rz) * std::cos(rx), std::cos(rz) * std::cos(rx), std::sin(rx)};
}

void OrbitCamera::reset(const Box& bounds, int width, int height) {
    tilt_ = 55, azimuth_ = 25;
    fit(bounds, width, height);
}

void OrbitCamera::look(const Camera& c) {
    Vec3 offset = c.eye - c.target;
    const double distance = length(offset);
    if (!(distance > 0)) return;  // Camera::validate refuses eye == target; keep the current view
    distance_ = distance;
    target_ = c.target;
    fov_degrees = c.fov_degrees;
    projection = c.projection;
    Vec3 v = offset / distance;
    // Inverse of toward_eye(): v = (sin az sin tilt, -cos az sin tilt, cos tilt).
    tilt_ = std::acos(std::clamp(v.z, -1.0, 1.0)) * 180 / kPi;
    // Straight down or up the azimuth is only in the up vector: up() = (-sin az, cos az, 0) there.
    azimuth_ = std::hypot(v.x, v.y) > 1e-12 ? std::atan2(v.x, -v.y) * 180 / kPi
                                             : std::atan2(-c.up.x, c.up.y) * 180 / kPi;
}

void OrbitCamera::fit(const Box& bounds, int width, int height) {
    Camera fitted = fit_camera(bounds, width, height, fov_degrees);
    target_ = fitted.target;
    distance_ = length(fitted.eye - fitted.target);
}

void OrbitCamera::rotate(double dx, double dy) {
    azimuth_ = std::fmod(azimuth_ - 0.5 * dx, 360.0);
    tilt_ = std::fmod(tilt_ - 0.5 * dy, 360.0);
}

void OrbitCamera::pan(double dx, double dy, int viewport_height) {
    // One pixel at the target's distance: the model follows the mouse.
    double per_pixel = 2.0 * distance_ * std::tan(rad(fov_degrees) / 2) / std::max(viewport_height, 1);
    Vec3 f = -toward_eye();
    Vec3 r = normalize(cross(f, up()));
    target_ = target_ - r * (dx * per_pixel) + up() * (dy * per_pixel);
}

void OrbitCamera::zoom(double steps) { distance_ *= std::pow(0.9, steps); }

Camera OrbitCamera::camera() const {
    Camera c;
    c.target = target_;
    c.eye = target_ + toward_eye() * distance_;
    c.up = up();
    c.fov_degrees = fov_degrees;
    c.projection = projection;
    return c;
}

void OrbitCamera::depth_range(double& near_plane, double& far_plane) const {
    // Everything drawn lies within scene_radius_ of scene_center_, wherever the target was panned;
    // the margin keeps it off the planes, the floor keeps 24-bit depth precision usable.
    double d = length(camera().eye - scene_center_);
    far_plane = d + 1.5 * scene_radius_;
    // Ortho depth is linear and may be negative (OpenSCAD draws what is behind the eye).
    near_plane = projection == Projection::Orthographic ? d - 1.5 * scene_radius_
                                                        : std::max(d - 1.5 * scene_radius_, far_plane * 1e-4);
}

void OrbitCamera::depth_row(double& x, double& y) const {
    double n = 0, f = 0;
    depth_range(n, f);
    if (projection == Projection::Orthographic) {
        x = -2 / (f - n), y = -(f + n) / (f - n);  // glOrtho
    } else {
        x = (f + n) / (n - f), y = 2 * f * n / (n - f);  // gluPerspective
    }
}

Mat4 OrbitCamera::view_projection(int width, int height) const {
    Camera c = camera();
    Vec3 f = normalize(c.target - c.eye);
    Vec3 r = normalize(cross(f, c.up));
    Vec3 u = cross(r, f);
    double p22 = 0, p23 = 0;
    depth_row(p22, p23);
    const bool ortho = projection == Projection::Orthographic;
    // Ortho: the view is as high at every depth as the perspective view is at the target.
    double th = std::tan(rad(fov_degrees) / 2) * (ortho ? distance_ : 1.0), a = double(width) / std::max(height, 1);
    // gluPerspective (or glOrtho) times gluLookAt, written out: rows of the view matrix are r, u, -f.
    double p00 = 1 / (th * a), p11 = 1 / th;
    double view[3][4] = {{r.x, r.y, r.z, -dot(r, c.eye)}, {u.x, u.y, u.z, -dot(u, c.eye)},
                         {-f.x, -f.y, -f.z, dot(f, c.eye)}};
    Mat4 m{};
    for (int col = 0; col < 4; ++col) {
        m[size_t(col * 4 + 0)] = float(p00 * view[0][col]);
        m[size_t(col * 4 + 1)] = float(p11 * view[1][col]);
        m[size_t(col * 4 + 2)] = float(p22 * view[2][col] + (col == 3 ? p23 : 0));
        m[size_t(col * 4 + 3)] = ortho ? (col == 3 ? 1.0f : 0.0f) : float(-view[2][col]);
    }
    return m;
}

}  // namespace csgray::viewer
