// OpenSCAD 2021.01's command-line camera (`--camera`, `--imgsize`, `--viewall`, `--autocenter`,
// `--projection`), so that `csgray render|view|compare` given the same flags as
// `openscad -o x.png` frame the model the same way. The semantics follow OpenSCAD's Camera.cc,
// GLView.cc and openscad.cc at tag openscad-2021.01; docs/compare.md lists them and the one
// place csgray differs (bounds of the tree, not of the CGAL mesh).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/axes_overlay.h"
#include "core/camera.h"
#include "core/math.h"
#include "core/status.h"

namespace csgray::cli {

struct OpenScadCameraArgs {
    std::string camera;      // "tx,ty,tz,rx,ry,rz,dist" (gimbal) or "ex,ey,ez,cx,cy,cz" (vector)
    std::string imgsize;     // "W,H"
    bool viewall = false;    // fit the distance to the bounds
    bool autocenter = false; // with viewall: look at the bounds' center
    std::string projection;  // "p"/"perspective" or "o"/"ortho"/"orthogonal"

    // Whether any OpenSCAD camera flag was given: then the OpenSCAD camera replaces csgray's own
    // fitted view entirely (its default is OpenSCAD's too: 55/0/25, viewall, autocenter).
    bool any() const { return framing() || !projection.empty(); }
    // The flags that place the camera (all but --projection).
    bool framing() const { return !camera.empty() || !imgsize.empty() || viewall || autocenter; }
};

void add_openscad_camera_options(CLI::App& cmd, OpenScadCameraArgs& args);

// --imgsize=W,H into width and height; leaves them alone when the flag is absent.
Status openscad_image_size(const OpenScadCameraArgs& args, int& width, int& height);

// The camera openscad 2021.01 renders a PNG with, for a model whose bounds are `bounds`
// (empty: OpenSCAD's fallback of distance 140 at the origin), at width x height pixels.
Status openscad_camera(const OpenScadCameraArgs& args, const Box& bounds, int width, int height, Camera& out);

// OpenSCAD's --view=WORD,WORD,...: axes and scales are drawn (core/axes_overlay.h); edges,
// wireframe and crosshairs, which openscad also takes, are ignored with a warning each in
// `warnings` (csgray traces faces only); any other word is an error naming the valid ones.
void add_openscad_view_option(CLI::App& cmd, std::string& view);
Status openscad_view(const std::string& view, AxesStyle& style, std::vector<std::string>& warnings);

}  // namespace csgray::cli
