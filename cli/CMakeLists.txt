# cli: the csgray executable. Each command parses its flags and calls pipeline/, nothing more.
add_library(csgray_cli_lib STATIC app.cpp bench_command.cpp camera_options.cpp command_support.cpp compare_command.cpp
  convert_command.cpp info_command.cpp look_options.cpp peak_memory.cpp render_command.cpp scene_command.cpp vector_option.cpp
  view_command.cpp)
target_link_libraries(csgray_cli_lib PUBLIC csgray_pipeline csgray_compare csgray_viewer)
target_compile_definitions(csgray_cli_lib PRIVATE CSGRAY_VERSION="${PROJECT_VERSION}")

add_executable(csgray main.cpp)
target_link_libraries(csgray PRIVATE csgray_cli_lib)
# The export list the OCCT/VTK modules resolve csgray's functions through (top-level CMakeLists.txt).
set_property(TARGET csgray APPEND PROPERTY LINK_DEPENDS ${CMAKE_SOURCE_DIR}/cmake/module_exports.list)
