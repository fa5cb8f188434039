// The camera with csgray's exact pixel convention (outside checks depend on it):
// f = normalize(target - eye), r = normalize(cross(f, up)), u = cross(r, f), th = tan(fov/2),
// a = W/H; pixel (px, py), py = 0 at the top: x = (2(px+0.5)/W - 1) th a, y = (1 - 2(py+0.5)/H) th.
// Perspective (a pinhole at the eye): origin = eye, dir = normalize(f + x r + y u).
// Orthographic (OpenSCAD's glOrtho framing: the view is as high as the perspective view is at
// the target, 2 d th with d = |target - eye|): dir = f,
// origin = eye + d (x r + y u) - B f with B = 100 d, OpenSCAD's near plane 100 d behind the eye,
// so what lies behind the eye is drawn as openscad draws it. Hits are at t > 0 from that origin.
#pragma once
#include <string>

#include "core/math.h"
#include "core/renderer.h"
#include "core/status.h"

namespace csgray {

enum class Projection { Perspective, Orthographic };

// The view's frame and extents as the convention above defines them: what every ray maker and
// projection starts from (primary_ray, PrimaryRays, the GPU's view shader, the axes overlay), so
// all of them compute the same bits.
struct CameraBasis {
    Vec3 f, r, u;   // forward, right, up: orthonormal
    double th = 0;  // tan(fov/2)
    double a = 0;   // W/H
};

struct Camera {
    Vec3 eye{0, -10, 0};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 0, 1};
    double fov_degrees = 22.5;  // vertical; OpenSCAD's default
    Projection projection = Projection::Perspective;

    Ray primary_ray(int px, int py, int width, int height) const;
    CameraBasis basis(int width = 1, int height = 1) const;
    // Rejects eye == target, an up parallel to the view and fov outside (0, 180).
    Status validate() const;

    double distance() const { return length(target - eye); }
    // Orthographic: half the view's height in world units, d tan(fov/2) (GLView::setupCamera).
    double ortho_half_height() const;
    // Orthographic: how far behind the eye the rays start (OpenSCAD's near plane, 100 d).
    double ortho_backoff() const { return 100.0 * distance(); }
};

// The same view in the other projection, as OpenSCAD's ortho toggle does: eye, target, up and
// fov stay, so the model keeps its size at the target's distance. Converting back is exact.
Camera with_projection(const Camera& c, Projection p);

// "o"/"ortho"/"orthogonal" or "p"/"perspective" (openscad's --projection words); false otherwise.
bool parse_projection(const std::string& word, Projection& out);

// OpenSCAD's default view direction (rotation 55, 0, 25), at a distance where the bounding
// sphere of `bounds` fills the smaller field of view.
Camera fit_camera(const Box& bounds, int width, int height, double fov_degrees = 22.5);

}  // namespace csgray
