# geometry: the shapes every consumer must build alike, as plain functions over core's types:
# OpenSCAD 2021.01's faceting, tessellation to a chord error, the unit shapes, and facets turned
# into exact convex polyhedra or meshes, OpenSCAD's text() outlines. Depends on core/, and for
# text() on FreeType, HarfBuzz and fontconfig (the libraries openscad itself shapes text with).
add_library(csgray_geometry STATIC
  openscad_facets.cpp
  polyhedron.cpp
  smooth_tessellation.cpp
  unit_shapes.cpp
  font_lookup.cpp
  text_2d.cpp
)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CSGRAY_TEXT REQUIRED IMPORTED_TARGET freetype2 harfbuzz fontconfig)
target_link_libraries(csgray_geometry PUBLIC csgray_core PRIVATE PkgConfig::CSGRAY_TEXT)
