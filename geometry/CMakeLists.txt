# geometry: the shapes every consumer must build alike, as plain functions over core's types:
# OpenSCAD 2021.01's faceting, tessellation to a chord error, the unit shapes, and facets turned
# into exact convex polyhedra or meshes; its 2D shapes, 2D operations (Clipper) and extrusions.
# Depends on core/, Clipper (libpolyclipping) and GLU's tessellator.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
add_library(csgray_geometry STATIC
  openscad_facets.cpp
  polyhedron.cpp
  smooth_tessellation.cpp
  unit_shapes.cpp
  shapes_2d.cpp
  clipper_2d.cpp
  tessellate_2d.cpp
  extrude.cpp
)
target_link_libraries(csgray_geometry PUBLIC csgray_core PRIVATE PkgConfig::POLYCLIPPING PkgConfig::GLU)
