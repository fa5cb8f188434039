// The viewer's camera, driven like OpenSCAD's: it orbits a target (azimuth about z, tilt from
// the +z axis), pans the target in the view plane and zooms the distance. Pure math, no GL:
// `camera()` is a core Camera, so the viewer's rays are exactly `csgray render`'s for the same view.
#pragma once
#include <array>
#include <cmath>

#include "core/camera.h"
#include "core/math.h"

namespace csgray::viewer {

using Mat4 = std::array<float, 16>;  // column-major, as glUniformMatrix4fv takes it

class OrbitCamera {
public:
    // OpenSCAD's default angles (tilt 55, azimuth 25), distance fitted to `bounds` as
    // fit_camera does, so the first frame equals `csgray render`'s default view.
    void reset(const Box& bounds, int width, int height);
    // Takes over another camera's view (`view --camera`): the same eye, target and field of
    // view; the up vector is the orbit's own (this camera has no roll), which equals `c.up`
    // whenever c.up lies in the vertical plane through the view, as OpenSCAD's cameras do.
    void look(const Camera& c);
    // Keeps the angles, recenters on `bounds` and sets the distance that fits them (key F).
    void fit(const Box& bounds, int width, int height);

    void rotate(double dx_pixels, double dy_pixels);                  // left drag
    void pan(double dx_pixels, double dy_pixels, int viewport_height);  // right drag
    void zoom(double wheel_steps);                                     // scroll wheel
    // OpenSCAD's view presets (View menu, Ctrl+4 .. Ctrl+0): only the angles change, as there;
    // tilt from +z and azimuth about z in degrees, `--camera`'s rot_x and rot_z.
    void set_angles(double tilt_degrees, double azimuth_degrees) { tilt_ = tilt_degrees, azimuth_ = azimuth_degrees; }
    void turn(double d_azimuth_degrees) { azimuth_ = std::fmod(azimuth_ + d_azimuth_degrees, 360.0); }
    // OpenSCAD's View > Center: the orbit's target back to the origin, angles and distance kept.
    void center() { target_ = {0, 0, 0}; }
    double tilt() const { return tilt_; }
    double azimuth() const { return azimuth_; }
    double distance() const { return distance_; }
    Vec3 target() const { return target_; }

    Camera camera() const;
    // Raster matrices matching camera(): the grid and axes drawn with them line up with the
    // traced surface, and `depth_range` gives the near/far planes the traced depth is mapped with.
    Mat4 view_projection(int width, int height) const;
    void depth_range(double& near_plane, double& far_plane) const;
    // view_projection()'s z row, z_clip = x z_eye + y (w_clip = -z_eye, or 1 in ortho), which
    // the display pass maps the traced depth with.
    void depth_row(double& x, double& y) const;
    // What must stay between the near and far planes: the model and the grid around it.
    void set_scene_sphere(Vec3 center, double radius) { scene_center_ = center, scene_radius_ = radius; }

    double fov_degrees = 22.5;
    // Kept by look() and every move; camera() hands it on (the ortho key flips it).
    Projection projection = Projection::Perspective;

private:
    Vec3 toward_eye() const;
    Vec3 up() const;
    Vec3 target_{0, 0, 0};
    double distance_ = 10;
    double tilt_ = 55, azimuth_ = 25;  // degrees
    Vec3 scene_center_{0, 0, 0};
    double scene_radius_ = 1;
};

}  // namespace csgray::viewer
