# cpu_reference: the shared kernel behind Embree 3 user geometry, parallel with TBB; and
# mesh_renderer, a triangle mesh (CGAL's ground truth) on Embree's own triangles.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)

add_library(csgray_cpu_reference STATIC embree_renderer.cpp mesh_renderer.cpp)
target_link_libraries(csgray_cpu_reference PUBLIC csgray_core embree TBB::tbb)
