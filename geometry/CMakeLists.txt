# geometry: the shapes every consumer must build alike, as plain functions over core's types:
# OpenSCAD 2021.01's faceting, tessellation to a chord error, the unit shapes, and facets turned
# into exact convex polyhedra or meshes; its 2D shapes, 2D operations (Clipper) and extrusions,
# text() outlines, 3D hulls and Minkowski sums, surface() heightmaps. Depends on core/, Clipper
# (libpolyclipping), GLU's tessellator, FreeType/HarfBuzz/fontconfig (the libraries openscad
# itself shapes text with) and qhull.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
pkg_check_modules(CSGRAY_TEXT REQUIRED IMPORTED_TARGET freetype2 harfbuzz fontconfig)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
pkg_check_modules(GEOMETRY_LIBZIP REQUIRED IMPORTED_TARGET libzip)
add_library(csgray_geometry STATIC
  hull_3d.cpp
  mesh_shadow.cpp
  minkowski_3d.cpp
  openscad_facets.cpp
  polyhedron.cpp
  face_triangulation.cpp
  smooth_tessellation.cpp
  surface_heightmap.cpp
  unit_shapes.cpp
  shapes_2d.cpp
  clipper_2d.cpp
  tessellate_2d.cpp
  extrude.cpp
  font_lookup.cpp
  text_2d.cpp
  dxf_reader.cpp
  svg_reader.cpp
  amf_reader.cpp
  threemf_reader.cpp
  zip_entry.cpp
  xml_document.cpp
)
find_package(Qhull REQUIRED CONFIG)
target_link_libraries(csgray_geometry PUBLIC csgray_core PRIVATE PkgConfig::POLYCLIPPING PkgConfig::GLU PkgConfig::CSGRAY_TEXT PkgConfig::LIBXML2 PkgConfig::GEOMETRY_LIBZIP
  Qhull::qhull_r)
