// OpenSCAD 2021.01's text(), in-process: the same font (geometry/font_lookup.h), the same HarfBuzz
// shaping, scale, Bézier flattening and alignment as its FreetypeRenderer, DrawingCallback and
// TextModule, so the outlines have openscad's own vertices (compared with its exports in
// tests/geometry/text_2d_test.cpp).
//
// The result is the raw glyph outlines, which OpenSCAD never hands on as they are: its
// GeometryEvaluator::visit(TextNode) unions them at once, ClipperUtils::apply(glyphs, ctUnion)
// (first glyph the subject, the others the clip, both pftNonZero, at CLIPPER_SCALE 2^16,
// orientation kept because DrawingCallback marks each glyph's Polygon2d sanitized), then
// CleanPolygon on each result outline. That union is what its exports and later nodes see, so a
// caller unions these outlines the same way: non-zero fill, never even-odd, since TrueType glyphs
// wind clockwise and PostScript ones counter-clockwise. Outlines may therefore wind either way
// here and `sanitized` is false.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/status.h"
#include "geometry/polygon2d.h"

namespace csgray::geometry {

// text()'s arguments as the .csg export prints them (after TextModule's detection). direction and
// script are detected as openscad does when empty or not a valid HarfBuzz name: a .csg text() whose
// text has no script of its own ("123") is printed without `script`, and must be given script = ""
// (HarfBuzz then shapes with an invalid script, as openscad does), not the default here.
struct TextParams {
    std::string text;
    double size = 10;
    std::string font;  // fontconfig "Family:style=Style"; empty: "Liberation Sans:style=Regular"
    std::string halign = "left", valign = "baseline";
    double spacing = 1;
    std::string direction = "ltr", language = "en", script = "latn";
    double fn = 0, fa = 12, fs = 2;
};

// Bounds checked before anything is allocated for them: longer texts, and outlines with more
// points (the Bézier segments decided from $fn/$fa/$fs times the glyphs' control points), are
// refused with an error rather than shaped for minutes or run out of memory.
constexpr size_t kTextMaxBytes = size_t(1) << 20;
constexpr size_t kTextMaxPoints = size_t(1) << 24;

// The points per Bézier curve: TextModule's max(floor(get_fragments_from_r(size, $fn, $fs, $fa) / 8)
// + 1, 2), with $fa and $fs as given (text() does not raise them to 0.01 as primitives do).
// Returns -1 where openscad's fragment count leaves int (a huge $fn, or $fa = $fs = 0).
long text_segments(double size, double fn, double fs, double fa);

// The outlines of each glyph, in shaping order (empty glyphs, such as spaces, are left out as
// DrawingCallback leaves them out): what ClipperUtils::apply receives. The closing point that
// FreeType's decomposition repeats at the end of each contour is dropped (Outline2d never repeats
// its first point); otherwise every point is openscad's, in its order.
//
// Empty text, or a font where openscad renders nothing (see font_face), is success with no glyphs.
// A missing font family falls back to fontconfig's best match without a warning, as in 2021.01.
// Messages openscad prints on the way (an unknown halign or valign, a glyph that fails to load) are
// appended to `warnings`, in its wording. Errors: a size or spacing that is not finite, a segment
// count or output beyond the bounds above, coordinates that overflow.
Status text_2d_glyphs(const TextParams& params, std::vector<Polygon2d>& glyphs,
                      std::vector<std::string>* warnings = nullptr);

// All glyphs' outlines in one polygon (not sanitized; union it with non-zero fill, as above).
Status text_2d(const TextParams& params, Polygon2d& out, std::vector<std::string>* warnings = nullptr);

}  // namespace csgray::geometry
