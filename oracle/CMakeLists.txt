find_package(TBB REQUIRED)

add_library(csgray_oracle STATIC
  local_frame.cpp
  primitive_crossings.cpp
  point_inside.cpp
  torus_line.cpp
  membership.cpp
  oracle.cpp
  oracle_renderer.cpp
  volume.cpp
)
target_link_libraries(csgray_oracle PUBLIC csgray_core TBB::tbb)
