#include "core/camera.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace csgray {

CameraBasis Camera::basis(int width, int height) const {
    CameraBasis b;
    b.f = normalize(target - eye);
    b.r = normalize(cross(b.f, up));
    b.u = cross(b.r, b.f);
    b.th = std::tan(fov_degrees * kPi / 360.0);
    b.a = double(width) / double(height);
    return b;
}

Ray Camera::primary_ray(int px, int py, int width, int height) const {
    const auto [f, r, u, th, a] = basis(width, height);
    double x = (2.0 * (px + 0.5) / width - 1.0) * th * a;
    double y = (1.0 - 2.0 * (py + 0.5) / height) * th;
    if (projection == Projection::Orthographic) {
        double d = distance();
        return Ray{eye + d * (x * r + y * u) - ortho_backoff() * f, f, 0.0};
    }
    return Ray{eye, normalize(f + x * r + y * u), 0.0};
}

double Camera::ortho_half_height() const { return distance() * std::tan(fov_degrees * kPi / 360.0); }

Camera with_projection(const Camera& c, Projection p) {
    Camera out = c;
    out.projection = p;
    return out;
}

bool parse_projection(const std::string& word, Projection& out) {
    // openscad.cc: anything starting otherwise is refused there too.
    if (word == "o" || word == "ortho" || word == "orthogonal") {
        out = Projection::Orthographic;
        return true;
    }
    if (word == "p" || word == "perspective") {
        out = Projection::Perspective;
        return true;
    }
    return false;
}

Status Camera::validate() const {
    if (!is_finite(eye) || !is_finite(target) || !is_finite(up))
        return Status::error({}, "camera: eye, target and up must be finite");
    if (length(target - eye) == 0) return Status::error({}, "camera: eye and target coincide");
    Vec3 f = normalize(target - eye);
    if (length(up) == 0 || length(cross(f, normalize(up))) < 1e-9)
        return Status::error({}, "camera: up is parallel to the view direction; pass another --up");
    if (!(fov_degrees > 0 && fov_degrees < 180)) return Status::error({}, "camera: --fov must be in (0, 180) degrees");
    return Status::success();
}

Camera fit_camera(const Box& bounds, int width, int height, double fov_degrees) {
    Camera cam;
    cam.fov_degrees = fov_degrees;
    Vec3 center = bounds.empty() ? Vec3{} : bounds.center();
    double radius = bounds.empty() ? 1.0 : std::max(0.5 * bounds.diagonal(), 1e-6);
    // OpenSCAD rotates the scene 55 degrees about x, then 25 about z: the eye sits front-right-above.
    double rx = 55 * kPi / 180, rz = 25 * kPi / 180;
    Vec3 toward_eye{std::sin(rz) * std::sin(rx), -std::cos(rz) * std::sin(rx), std::cos(rx)};
    double half_v = fov_degrees * kPi / 360.0;
    double half_h = std::atan(std::tan(half_v) * double(width) / double(height));
    double dist = radius / std::sin(std::min(half_v, half_h));
    cam.target = center;
    cam.eye = center + toward_eye * dist;
    cam.up = {0, 0, 1};
    return cam;
}

}  // namespace csgray
