// OpenSCAD's colour schemes (Preferences > 3D View, --colorscheme): the built-in Cornfield plus
// the JSON files OpenSCAD installs, and the Look a frame is painted with.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/status.h"

// CsgPrimitive.info.z bits (set by flatten, read where the colour is chosen; the viewer's
// shaders/view_main.comp repeats them): how the preview colours a primitive's surface.
#define CSG_PRIM_FLAG_CUT 1u    // on the subtracted side of an odd number of differences: a cut face
#define CSG_PRIM_FLAG_COLOR 2u  // color() given: CsgPrimitive.color is the user's, not the default

namespace csgray {

// The colours of one scheme, named after OpenSCAD's keys (src/colormap.cc).
struct ColorScheme {
    std::string name;          // as OpenSCAD spells it: "Cornfield", "Tomorrow Night"
    Rgb8 background;           // "background"
    std::optional<Rgb8> background_bottom;  // a vertical gradient's bottom colour (FreeCAD's look only)
    bool cut_faces = true;                   // false: cut faces look like any other (FreeCAD)
    Rgb8 base;                 // "opencsg-face-front": the preview's default surface colour
    Rgb8 cut;                  // "opencsg-face-back": surfaces a difference() cut (preview)
    Rgb8 cgal_face_front;      // "cgal-face-front": the final render's surfaces (--render)
    Rgb8 cgal_face_back;       // "cgal-face-back"
    Rgb8 cgal_face_2d;         // "cgal-face-2d"
    Rgb8 cgal_edge_front;      // "cgal-edge-front"
    Rgb8 cgal_edge_back;       // "cgal-edge-back"
    Rgb8 axes;                 // "axes-color"
    Rgb8 crosshair;            // "crosshair"
    // Not in the files: OpenSCAD's renderer fixes them for every scheme (src/renderer.cc).
    Rgb8 highlight{255, 81, 81};      // '#' objects, drawn at alpha 128/255
    Rgb8 background_modifier{180, 180, 180};  // '%' objects, drawn at alpha 128/255
};

// OpenSCAD's built-in default scheme (compiled in, not a file).
ColorScheme cornfield_scheme();

// FreeCAD's look for .FCStd documents: its default shape colour (0.8 grey) on its default
// background gradient; no cut colour (FreeCAD draws a result, not a CSG preview).
ColorScheme freecad_scheme();

// Where OpenSCAD installs its render schemes.
inline constexpr const char* kOpenScadSchemeDir = "/usr/share/openscad/color-schemes/render";

// Parses one scheme file of OpenSCAD's format ({"name": ..., "colors": {"background": "#rrggbb", ...}});
// a missing colour keeps Cornfield's. Errors name the file.
Status parse_color_scheme(const std::string& text, const std::string& file, ColorScheme& out);

// Cornfield plus every readable *.json scheme in `dir` (a missing folder: Cornfield alone), sorted
// by name; files that do not parse are skipped (OpenSCAD skips them too).
std::vector<ColorScheme> installed_color_schemes(const std::string& dir = kOpenScadSchemeDir);

// The scheme named exactly `name`; an unknown name is an error listing the known ones.
Status find_color_scheme(const std::string& name, ColorScheme& out, const std::string& dir = kOpenScadSchemeDir);

// What render_frame paints with: OpenSCAD's preview (opencsg-face-front/back, color() as given)
// or its final render (--render: cgal-face-front, cgal-face-back on cut faces, no color()).
struct Look {
    Rgb8 background{255, 255, 229};         // top row of the frame
    Rgb8 background_bottom{255, 255, 229};  // bottom row; rows between blend linearly
    Rgb8 base{249, 215, 44};
    Rgb8 cut{157, 203, 81};
    bool cut_faces = true;      // false: cut surfaces in `base` too (FreeCAD's look)
    bool object_colors = true;  // false: color() ignored, as OpenSCAD's CGAL render does
    bool modifiers = true;      // false: `#` and `%` not drawn, as OpenSCAD's CGAL render does
    Rgb8 axes{0, 0, 0};         // --view=axes,scales
};

enum class LookMode { Preview, Render };
Look make_look(const ColorScheme& scheme, LookMode mode);

}  // namespace csgray
