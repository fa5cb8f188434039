# geometry: the shapes every consumer must build alike, as plain functions over core's types:
# OpenSCAD 2021.01's faceting, tessellation to a chord error, the unit shapes, and facets turned
# into exact convex polyhedra or meshes, and OpenSCAD's hull, minkowski and surface. Depends on
# core/ and qhull (the reentrant C library, for the convex hulls).
add_library(csgray_geometry STATIC
  hull_3d.cpp
  minkowski_3d.cpp
  openscad_facets.cpp
  polyhedron.cpp
  smooth_tessellation.cpp
  surface_heightmap.cpp
  unit_shapes.cpp
)
find_package(Qhull REQUIRED CONFIG)
target_link_libraries(csgray_geometry PUBLIC csgray_core PRIVATE Qhull::qhull_r)
