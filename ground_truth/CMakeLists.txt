# ground_truth: a tree evaluated into an exact mesh with CGAL's corefinement booleans, the judge
# the tracers are compared against. CGAL is included by exact_mesh.cpp and nef_fallback.cpp alone.
find_package(CGAL REQUIRED)

add_library(csgray_ground_truth STATIC
  evaluate.cpp
  exact_mesh.cpp
  mesh_boolean.cpp
  mesh_cache.cpp
  mesh_volume.cpp
  nef_fallback.cpp
  separation.cpp
  tessellate.cpp
)
target_link_libraries(csgray_ground_truth PUBLIC csgray_core PRIVATE csgray_geometry csgray_exporters CGAL::CGAL)
