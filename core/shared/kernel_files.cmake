# The shared kernel's files (this folder) in the order a shader pastes them: the one list.
# GLSL has no #include, so cmake/assemble_glsl.cmake pastes them in this order (the GPU tracer's
# and viewer's shaders, the tests' offline compile check); the C++ side includes the generated
# core/kernel_files.h, made from the same list. Each entry is FILE:PART, PART saying where C++
# takes the file (C++ includes the parts in this order, so the list must keep them in it):
#   glsl       GLSL only (glsl_prelude.glsl's C++ counterpart is glsl_shim.h; the buffers of
#              glsl_buffers.glsl are kernel::CsgSceneView)
#   layout     the flat scene's structs: core/flat_scene.h
#   vocabulary names C++ code and tests use without the kernel: core/kernel.h
#   functions  the kernel itself, with internal linkage: core/kernel.cpp
set(CSGRAY_KERNEL_FILES
  glsl_prelude.glsl:glsl
  csg_layout.glsl.h:layout
  glsl_buffers.glsl:glsl
  csg_actions.glsl.h:vocabulary
  csg_table.glsl.h:functions
  csg_primitives.glsl.h:functions
  csg_membership.glsl.h:functions
  csg_cover_walk.glsl.h:functions
  csg_traversal.glsl.h:functions
  csg_objects.glsl.h:functions
)

# csgray_kernel_glsl(OUT): the list's files as full paths, in paste order.
function(csgray_kernel_glsl out)
  set(files)
  foreach(entry IN LISTS CSGRAY_KERNEL_FILES)
    string(REGEX REPLACE ":.*" "" file "${entry}")
    list(APPEND files ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/${file})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# csgray_assemble_kernel(COMP MAIN): a build rule that pastes the kernel plus MAIN into the
# compute shader COMP (cmake/assemble_glsl.cmake).
function(csgray_assemble_kernel comp main)
  csgray_kernel_glsl(inputs)
  list(APPEND inputs ${main})
  get_filename_component(dir ${comp} DIRECTORY)
  set(script ${CMAKE_SOURCE_DIR}/cmake/assemble_glsl.cmake)
  # '|' instead of ';' so the list survives the shell; the script splits it again.
  string(REPLACE ";" "|" input_list "${inputs}")
  add_custom_command(OUTPUT ${comp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${comp} -DINPUTS=${input_list} -P ${script}
    VERBATIM
    DEPENDS ${inputs} ${script} ${CMAKE_CURRENT_FUNCTION_LIST_FILE})
endfunction()

# csgray_write_kernel_includes(HEADER): writes (at configure time, only when it changes) the C++
# includes of the list's non-GLSL files, one #ifdef block per part: CSG_KERNEL_LAYOUT,
# CSG_KERNEL_VOCABULARY, CSG_KERNEL_FUNCTIONS.
function(csgray_write_kernel_includes header)
  set(parts layout vocabulary functions)
  set(text "// Generated from core/shared/kernel_files.cmake (the kernel's one file list); do not edit.\n")
  string(APPEND text "// Included once per part, inside namespace csgray::kernel, with CSG_KERNEL_<PART> defined.\n")
  set(last 0)
  foreach(entry IN LISTS CSGRAY_KERNEL_FILES)
    string(REGEX REPLACE ":.*" "" file "${entry}")
    string(REGEX REPLACE ".*:" "" part "${entry}")
    if(part STREQUAL "glsl")
      continue()
    endif()
    list(FIND parts ${part} index)
    if(index LESS 0)
      message(FATAL_ERROR "kernel_files.cmake: ${file} has an unknown part '${part}'")
    endif()
    if(index LESS last)
      message(FATAL_ERROR "kernel_files.cmake: ${file} (${part}) comes after a later part; C++ includes the parts in order")
    endif()
    set(last ${index})
    string(TOUPPER ${part} macro)
    string(APPEND text "#ifdef CSG_KERNEL_${macro}\n#include \"core/shared/${file}\"\n#endif\n")
  endforeach()
  # A kernel file left off the list would be pasted nowhere: every one in this folder is listed.
  file(GLOB present CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_FUNCTION_LIST_DIR} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/*.glsl
       ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/*.glsl.h)
  foreach(file IN LISTS present)
    if(NOT ";${CSGRAY_KERNEL_FILES};" MATCHES ";${file}:")
      message(FATAL_ERROR "kernel_files.cmake: core/shared/${file} is not on the list")
    endif()
  endforeach()
  file(CONFIGURE OUTPUT ${header} CONTENT "${text}" @ONLY)
endfunction()
