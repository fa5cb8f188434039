// OpenSCAD 2021.01's SVG import (its import_svg.cc over its own libsvg), for import("x.svg"): the
// outlines it makes, point for point, so the 2D pipeline gives openscad's mesh.
//
// Read as 2021.01 reads it: the XML walked by libxml2's text reader (what libsvg uses), <defs>
// skipped, <svg> width/height in its units (none: 1/dpi inch, px: 1/96 inch, pt, pc, in, cm, mm),
// viewBox and preserveAspectRatio; <g>, <rect> (rounded corners as its arc path), <circle> and
// <ellipse> (40 points), <polygon>, <path> (M L H V C S Q T A Z, its tokenizer's number splitting,
// 20 points per curve, its arc steps); strokes as libsvg makes them (<line>, <polyline> and open
// subpaths: Clipper offsets by half the stroke-width on a 10^4 grid, linecap and linejoin from the
// attribute or the style); <text>/<tspan> make nothing; transform= matrix, translate, scale,
// rotate, skewX, skewY (OpenSCAD's degree trigonometry), from the element up to (not including)
// the root. Each shape is one polygon; they are
// unioned (non-zero) after each is sanitized, as ClipperUtils::apply does. A nested <svg> is read
// as libsvg reads it (not as a browser would): its x, y and transform= are ignored, its width,
// height and viewBox become the page for every shape, and it stays open to its end's parent.
#pragma once
#include <string>
#include <string_view>

#include "core/limits.h"
#include "core/status.h"
#include "geometry/polygon2d.h"

namespace csgray::geometry {

struct SvgOptions {
    double dpi = 72;      // ImportNode's SVG_DEFAULT_DPI
    bool center = false;  // the outlines' bounding box centred on the origin
    Limits limits;
};

// The unioned outlines of the SVG text, sanitized. Malformed XML is an error naming the line
// (OpenSCAD logs an error and makes nothing).
Status parse_svg(std::string_view text, const std::string& display_name, const SvgOptions& options, Polygon2d& out,
                 Diagnostics* warnings = nullptr);

// parse_svg of a file; a file that cannot be read is an error.
Status read_svg_file(const std::string& path, const SvgOptions& options, Polygon2d& out,
                     Diagnostics* warnings = nullptr);

}  // namespace csgray::geometry
