#include "cli/camera_options.h"

#include <cmath>
#include <vector>

#include "cli/vector_option.h"

namespace csgray::cli {

namespace {

constexpr double kDefaultDistance = 140.0;  // Camera.cc DEFAULT_DISTANCE
constexpr double kDefaultFov = 22.5;        // Camera.cc DEFAULT_FOV, vertical (gluPerspective)

double radians(double degrees) { return degrees * kPi / 180.0; }
double degrees(double radians) { return radians * 180.0 / kPi; }

// v rotated by `deg` degrees about the x, y or z axis (right-handed, as glRotated).
Vec3 rotate_x(Vec3 v, double deg) {
    double c = std::cos(radians(deg)), s = std::sin(radians(deg));
    return {v.x, c * v.y - s * v.z, s * v.y + c * v.z};
}
Vec3 rotate_y(Vec3 v, double deg) {
    double c = std::cos(radians(deg)), s = std::sin(radians(deg));
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}
Vec3 rotate_z(Vec3 v, double deg) {
    double c = std::cos(radians(deg)), s = std::sin(radians(deg));
    return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

double wrap(double angle) { return std::fmod(360.0 + angle, 360.0); }

// OpenSCAD's gimbal state: the scene is translated by -vpt, rotated by object_rot (x, then y,
// then z as glRotated calls, so z acts first on a vertex) and viewed from (0, -distance, 0)
// looking along +y with +z up (GLView::setupCamera).
struct Gimbal {
    Vec3 vpt;
    Vec3 object_rot{wrap(90 - 55), 0, wrap(-25)};  // Camera::resetView: $vpr = [55, 0, 25]
    double distance = kDefaultDistance;
};

// The inverse of the model-view rotation Rx(ox) Ry(oy) Rz(oz), applied to a camera-space vector.
Vec3 to_world(const Gimbal& g, Vec3 v) {
    return rotate_z(rotate_y(rotate_x(v, -g.object_rot.x), -g.object_rot.y), -g.object_rot.z);
}

}  // namespace

void add_openscad_camera_options(CLI::App& cmd, OpenScadCameraArgs& args) {
    cmd.add_option("--camera", args.camera,
                   "OpenSCAD camera: translate_x,y,z,rot_x,y,z,dist (gimbal) or eye_x,y,z,center_x,y,z (vector)");
    cmd.add_option("--imgsize", args.imgsize, "OpenSCAD image size W,H (replaces --size)");
    cmd.add_flag("--viewall", args.viewall, "As OpenSCAD: move the camera back until the model's bounds fit");
    cmd.add_flag("--autocenter", args.autocenter,
                 "As OpenSCAD: with --viewall, look at the center of the model's bounds");
    cmd.add_option("--projection", args.projection, "As OpenSCAD: o (orthographic; also ortho, orthogonal) or p (perspective, the default)");
}

void add_openscad_view_option(CLI::App& cmd, std::string& view) {
    cmd.add_option("--view", view,
                   "As OpenSCAD: comma-separated axes, scales (drawn); edges, wireframe, crosshairs are ignored with a warning");
}

Status openscad_view(const std::string& view, AxesStyle& style, std::vector<std::string>& warnings) {
    if (view.empty()) return Status::success();
    size_t start = 0;
    while (start <= view.size()) {
        size_t comma = view.find(',', start);
        std::string word = view.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (word == "axes") style.axes = true;
        else if (word == "scales") style.scales = true;
        else if (word == "edges" || word == "wireframe" || word == "crosshairs")
            warnings.push_back("--view=" + word + " is not supported (csgray draws the traced faces only); ignored");
        else
            return Status::error({}, "--view: unknown word '" + word +
                                         "'; openscad's are axes, scales (drawn by csgray), edges, wireframe, crosshairs");
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return Status::success();
}

Status openscad_image_size(const OpenScadCameraArgs& args, int& width, int& height) {
    if (args.imgsize.empty()) return Status::success();
    std::vector<double> v;
    if (!parse_numbers(args.imgsize, v) || v.size() != 2 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) ||
        v[0] < 1 || v[1] < 1)
        return Status::error({}, "--imgsize expects W,H (two positive integers), got '" + args.imgsize + "'");
    if (v[0] * v[1] > double(kMaxPixels) || v[0] > kMaxSide || v[1] > kMaxSide)
        return Status::error({}, "--imgsize " + args.imgsize + " is more than csgray's limit of " + std::to_string(kMaxPixels) +
                                     " pixels (8192x8192) or " + std::to_string(kMaxSide) + " a side: give a smaller --imgsize");
    width = int(v[0]);
    height = int(v[1]);
    return Status::success();
}

Status openscad_camera(const OpenScadCameraArgs& args, const Box& bounds, int width, int height, Camera& out) {
    Projection projection = Projection::Perspective;
    if (!args.projection.empty() && !parse_projection(args.projection, projection))
        return Status::error({}, "--projection expects 'o' or 'p' (ortho or perspective), got '" + args.projection + "'");
    Gimbal g;
    bool viewall = args.viewall, autocenter = args.autocenter;
    if (args.camera.empty()) {
        // openscad.cc get_camera: without --camera, both are on.
        viewall = autocenter = true;
    } else {
        std::vector<double> v;
        if (!parse_numbers(args.camera, v) || (v.size() != 6 && v.size() != 7))
            return Status::error({}, "--camera expects 7 numbers (translate_x,y,z,rot_x,y,z,dist) or 6 "
                                     "(eye_x,y,z,center_x,y,z), got '" + args.camera + "'");
        if (v.size() == 7) {
            // Camera::setVpt / setVpr: the user's rotation is stored as object_rot = (90-x, -y, -z).
            g.vpt = {v[0], v[1], v[2]};
            g.object_rot = {wrap(90 - v[3]), wrap(-v[4]), wrap(-v[5])};
            g.distance = v[6];
        } else {
            // Camera::setup, vector form: look from eye at center, no roll.
            Vec3 eye{v[0], v[1], v[2]}, center{v[3], v[4], v[5]};
            Vec3 dir = center - eye;
            g.vpt = center;
            g.distance = length(dir);
            g.object_rot.z = (dir.y == 0 && dir.x == 0) ? (dir.z < 0 ? 0 : 180) : -degrees(std::atan2(dir.y, dir.x)) + 90;
            g.object_rot.y = 0;
            g.object_rot.x = -degrees(std::atan2(dir.z, std::hypot(dir.x, dir.y)));
        }
    }
    // Camera::viewAll; export_png calls it only when viewall is set, so --autocenter alone does
    // nothing in 2021.01 either.
    if (viewall) {
        if (bounds.empty()) {
            g.vpt = {};
            g.distance = kDefaultDistance;
        } else {
            if (autocenter) g.vpt = bounds.center();
            double radius = length(bounds.center() - g.vpt) + bounds.diagonal() / 2;
            g.distance = radius / std::sin(radians(kDefaultFov / 2));
        }
    }
    if (!(g.distance > 0)) return Status::error({}, "--camera: the distance must be positive");
    (void)width, (void)height;  // gluPerspective: the vertical fov is fixed, the aspect follows W/H
    out.fov_degrees = kDefaultFov;
    out.target = g.vpt;
    out.eye = g.vpt + to_world(g, Vec3{0, -g.distance, 0});
    out.up = to_world(g, Vec3{0, 0, 1});
    // GLView::setupCamera: the ortho view is 2 d tan(fov/2) high, d the same viewer distance.
    out.projection = projection;
    return out.validate();
}

}  // namespace csgray::cli
