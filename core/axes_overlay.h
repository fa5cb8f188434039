// OpenSCAD's `--view=axes` and `--view=scales` drawn into a traced frame: the large axis cross
// through the origin (solid towards +, dashed towards -, each as long as the camera's distance),
// the scale ticks along it with their numbers (seven-segment strokes), and the small coloured
// axis cross in the lower left corner. The geometry follows OpenSCAD 2021.01's GLView.cc (showAxes, showScalemarkers, showSmallaxes):
// 1-pixel GL lines, glLineStipple(3, 0xAAAA) for the negative half, depth-tested against the
// traced surface (the model hides what lies behind it; the corner cross is drawn on top).
#pragma once
#include "core/camera.h"
#include "core/frame.h"

namespace csgray {

struct AxesStyle {
    bool axes = false;    // --view=axes: the large cross and the corner cross
    bool scales = false;  // --view=scales: ticks on the large cross (only with axes, as OpenSCAD)
    Rgb8 color{0, 0, 0};  // the scheme's axes-color (Cornfield: black)
};

// Draws into frame.color only (depth, normals and ids stay the model's).
void draw_axes(const Camera& camera, const AxesStyle& style, Frame& frame);

}  // namespace csgray
