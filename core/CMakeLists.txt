# core: the internal tree, the flat layout, the shared single-hit kernel and frame output.
# Depends on nothing else of ours; third-party: libpng, libdeflate, TBB and nlohmann json.
find_package(PNG REQUIRED)
# libdeflate: frame_io's PNG encoder (Debian 12's 1.14 ships no CMake package, so by hand).
find_path(LIBDEFLATE_INCLUDE_DIR libdeflate.h REQUIRED)
find_library(LIBDEFLATE_LIBRARY deflate REQUIRED)
# TBB: frames are generated and shaded in parallel rows.
find_package(TBB REQUIRED)

add_library(csgray_core STATIC
  atomic_file.cpp
  child_process.cpp
  module_loader.cpp
  cleanup_registry.cpp
  signals.cpp
  scratch_dir.cpp
  camera.cpp
  axes_overlay.cpp
  color_scheme.cpp
  convex_faces.cpp
  flatten.cpp
  frame_io.cpp
  input_file.cpp
  output_target.cpp
  kernel.cpp
  limits.cpp
  read_file.cpp
  cache_file.cpp
  box_bvh.cpp
  mesh_bvh.cpp
  object_level.cpp
  progress_line.cpp
  render_frame.cpp
  translucent_layers.cpp
  surface_color.cpp
  status.cpp
  tree.cpp
)
# nlohmann: OpenSCAD's colour scheme files are JSON (header-only).
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(csgray_core PUBLIC PNG::PNG TBB::tbb PRIVATE nlohmann_json::nlohmann_json ${LIBDEFLATE_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(csgray_core PRIVATE ${LIBDEFLATE_INCLUDE_DIR})
# The kernel's C++ includes, generated from its one file list (core/shared/kernel_files.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/shared/kernel_files.cmake)
csgray_write_kernel_includes(${CMAKE_BINARY_DIR}/generated/core/kernel_files.h)
target_include_directories(csgray_core PUBLIC ${CMAKE_BINARY_DIR}/generated)
