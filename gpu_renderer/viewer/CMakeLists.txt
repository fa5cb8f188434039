# viewer: `csgray view`, a GLFW window over the same shared-kernel compute shader as the headless
# tracer (its own main: one invocation per pixel, shaded into a storage buffer).
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)

# view_main.comp (the traced pixels) is embedded by gpu_renderer/CMakeLists.txt: the headless
# frame tracer shares it.
# The display, grid and overlay shaders are plain GLSL, embedded as they are.
set(VIEW_PLAIN_HEADERS)
foreach(pair display.vert:kViewDisplayVert display.frag:kViewDisplayFrag lines.vert:kViewLinesVert lines.frag:kViewLinesFrag
                 cpu_frame.frag:kViewCpuFrameFrag overlay.vert:kViewOverlayVert overlay.frag:kViewOverlayFrag)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 file)
  list(GET pair 1 name)
  set(header ${CSG_GENERATED_DIR}/gpu_renderer/${name}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CSG_GENERATED_DIR}/gpu_renderer
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/shaders/${file} -DOUTPUT=${header} -DNAME=${name}
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    VERBATIM
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${file} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake)
  list(APPEND VIEW_PLAIN_HEADERS ${header})
endforeach()

add_library(csgray_viewer STATIC
  bitmap_font.cpp
  cpu_view_pass.cpp
  key_script.cpp
  overlay.cpp
  software_gl.cpp
  csg_view_pass.cpp
  file_watch.cpp
  glfw_window.cpp
  grid_axes.cpp
  orbit_camera.cpp
  screenshot.cpp
  viewer.cpp
  ${VIEW_PLAIN_HEADERS}
)
target_link_libraries(csgray_viewer PUBLIC csgray_core csgray_gpu PRIVATE csgray_cpu_reference PkgConfig::EPOXY PkgConfig::GLFW3)
