# geometry: the shapes every consumer must build alike, as plain functions over core's types:
# OpenSCAD 2021.01's faceting, tessellation to a chord error, the unit shapes, and facets turned
# into exact convex polyhedra or meshes. Depends on core/ alone.
add_library(csgray_geometry STATIC
  openscad_facets.cpp
  polyhedron.cpp
  smooth_tessellation.cpp
  unit_shapes.cpp
)
target_link_libraries(csgray_geometry PUBLIC csgray_core)
