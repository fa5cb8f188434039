# gpu_renderer: the OpenGL 4.3+ compute-shader tracer over the shared kernel (core/shared/), headless
# through EGL, GL entry points loaded by libepoxy. The only component that includes GL/EGL headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

# csgray_embed_shader(OUT_HEADER NAME MAIN): assembles the shared kernel plus MAIN into one compute
# shader (csgray_assemble_kernel, the same paste the GLSL compile test uses) and embeds it as
# `csgray::gpu::NAME` in generated/gpu_renderer/NAME.h. Never a hand copy of the traversal.
include(${CMAKE_SOURCE_DIR}/core/shared/kernel_files.cmake)
set(CSG_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
function(csgray_embed_shader out_header name main)
  set(comp ${CSG_GENERATED_DIR}/gpu_renderer/${name}.comp)
  set(header ${CSG_GENERATED_DIR}/gpu_renderer/${name}.h)
  csgray_assemble_kernel(${comp} ${main})
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${comp} -DOUTPUT=${header} -DNAME=${name} -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    VERBATIM
    DEPENDS ${comp} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake)
  set(${out_header} ${header} PARENT_SCOPE)
endfunction()

csgray_embed_shader(TRACE_SHADER_HEADER kTraceShader ${CMAKE_CURRENT_SOURCE_DIR}/shaders/trace_main.comp)
# The viewer's per-pixel main: the viewer draws its pixels, GpuFrameTracer (bench's on-device
# path) builds it with CSG_VIEW_IMAGE and reads the image back. One shader for both.
csgray_embed_shader(VIEW_SHADER_HEADER kViewShader ${CMAKE_CURRENT_SOURCE_DIR}/viewer/shaders/view_main.comp)

add_library(csgray_gpu STATIC
  egl_context.cpp
  gl_buffer.cpp
  gl_limits.cpp
  gl_program.cpp
  gpu_device.cpp
  gpu_frame_tracer.cpp
  gpu_renderer.cpp
  kernel_source.cpp
  scene_buffers.cpp
  stack_size.cpp
  view_trace.cpp
  ${TRACE_SHADER_HEADER}
  ${VIEW_SHADER_HEADER}
)
target_include_directories(csgray_gpu PUBLIC ${CSG_GENERATED_DIR})
target_link_libraries(csgray_gpu PUBLIC csgray_core PRIVATE PkgConfig::EPOXY)
add_subdirectory(viewer)
