// OpenSCAD 2021.01's DXF reader (its DxfData, src/dxfdata.cc), for import("x.dxf") and the
// deprecated linear_extrude/rotate_extrude(file = "x.dxf"): the outlines it makes from a file,
// point for point and in its order, so the 2D pipeline (sanitize_2d, extrusions) gives the mesh
// openscad gives.
//
// What 2021.01 reads, and so what this reads: LINE, LWPOLYLINE (vertices and the closed flag;
// bulges are ignored), CIRCLE and ARC (fragments from the scaled radius and $fn/$fs/$fa, OpenSCAD's
// degree trigonometry), ELLIPSE (full or partial, radian angles), and INSERT of a BLOCK's lines
// (insertion point, rotation, x/y scale). Layers by group 8 (`layer` empty: all), `origin` and
// `scale` applied as it applies them, including its quirks: an ELLIPSE's axis vector and its ratio
// are shifted and scaled like points, a block's own lines are never shifted or scaled, and the
// layer is checked on the INSERT, not on the block's lines. Every other entity (POLYLINE/VERTEX,
// SPLINE, TEXT, ...) is skipped with its warning, as 2021.01 does; $INSUNITS is ignored.
//
// Segments are joined as it joins them: endpoints snapped to a 2^-10 grid (to an occupied
// neighbour cell when the point's own is free), open chains first (each from the first line, by
// file order, with an end no other line shares), then closed loops; closed loops' direction fixed
// only when no open chain exists; every outline reversed and an open chain closed.
#pragma once
#include <string>
#include <string_view>

#include "core/limits.h"
#include "core/status.h"
#include "geometry/polygon2d.h"

namespace csgray::geometry {

struct DxfOptions {
    std::string layer;  // only this layer's entities; empty: every layer
    double origin_x = 0, origin_y = 0;
    double scale = 1;
    double fn = 0, fs = 2, fa = 12;  // for CIRCLE, ARC and ELLIPSE
    Limits limits;                   // file size; segments counted against mesh_triangles
};

// The outlines of DXF text, not sanitized (sanitize_2d does that, as OpenSCAD does for every
// import). What OpenSCAD only warns about is a warning naming `display_name`:line, and the rest is
// read as OpenSCAD reads it: an unreadable group code stops the reading there ("Illegal ID"), a
// value that is not a number is skipped ("Illegal value"), an entity that lacks the values it needs
// adds nothing and (as in OpenSCAD) its values run on into the next entity ("Not enough input
// values"). A non-finite coordinate is skipped like an illegal value; a point beyond the grid's
// range (about 4.5e15) is an error, as is an entity that would make more segments than the limit.
Status parse_dxf(std::string_view text, const std::string& display_name, const DxfOptions& options, Polygon2d& out,
                 Diagnostics* warnings = nullptr);

// parse_dxf of a file. A file that cannot be read is an error (OpenSCAD warns and makes nothing).
Status read_dxf_file(const std::string& path, const DxfOptions& options, Polygon2d& out,
                     Diagnostics* warnings = nullptr);

}  // namespace csgray::geometry
