// What each supported OpenSCAD module means, read from its arguments: the primitives' shapes in
// their parent's frame, multmatrix's matrix and color()'s colour. Structure and the empty-child
// rules live in csg_reader.cpp.
#pragma once
#include <optional>
#include <string_view>

#include "core/tree.h"
#include "importers/openscad/csg_arguments.h"
#include "importers/openscad/csg_parser.h"
#include "geometry/openscad_facets.h"
#include "geometry/polyhedron.h"

namespace csgray::openscad {

// A primitive statement's contribution, in its parent's frame.
struct Solid {
    bool empty = true;  // OpenSCAD makes empty geometry (not an error) from degenerate sizes
    PrimitiveKind kind = PrimitiveKind::Box;
    Affine local;  // the unit shape -> the parent's frame
    double cone_r0 = 1, cone_r1 = 1;
    geometry::PolyhedronShape polyhedron;  // ConvexPolyhedron and Mesh
};

// OpenSCAD's lookup_radius: a numeric diameter `d_name` wins over the radius `r_name` (with a
// warning when both are given); nullopt when neither is a number.
std::optional<double> lookup_radius(const Arguments& a, const ReadContext& diag, const Statement& s,
                                    std::string_view r_name, std::string_view d_name);

// A statement's $fn, $fa, $fs (OpenSCAD's defaults where absent).
struct Resolution {
    double fn = 0, fa = 12, fs = 2;
};
Resolution read_resolution(const Arguments& a);

Status read_cube(const Statement& s, const ReadContext& diag, Solid& out);
// `faceted`: instead of the exact sphere / cone, the ConvexPolyhedron OpenSCAD 2021.01 would
// tessellate from $fn, $fa and $fs (geometry/openscad_facets.h), vertices in the parent's frame.
Status read_sphere(const Statement& s, const ReadContext& diag, Solid& out, bool faceted = false);
Status read_cylinder(const Statement& s, const ReadContext& diag, Solid& out, bool faceted = false);

// OpenSCAD 2021.01's get_fragments_from_r, the faceting's one formula (geometry/openscad_facets.h).
using geometry::openscad_fragments;
Status read_polyhedron(const Statement& s, const ReadContext& diag, Solid& out);

// multmatrix(m): the 4x4 matrix as OpenSCAD builds it (identity where entries are missing,
// divided by m[3][3]); its projective row is dropped, as OpenSCAD's renderer does.
Status read_multmatrix(const Statement& s, const ReadContext& diag, Affine& out);

// color(c, alpha). nullopt when OpenSCAD would consider the colour unset (any channel
// negative, e.g. color(alpha = 0.5) alone), so that an inner color() may still apply.
std::optional<Color> read_color(const Statement& s, const ReadContext& diag);

}  // namespace csgray::openscad
