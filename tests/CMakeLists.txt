# One gtest executable over every *_test.cpp below this folder; the folders mirror the
# components (tests/core, tests/importers/openscad, ...), plus cross-cutting property, robustness
# and CLI tests (tests/README.md lists them).
find_package(GTest REQUIRED)

file(GLOB_RECURSE CSGRAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(csgray_tests ${CSGRAY_TEST_SOURCES} test_helpers.cpp render_agreement.cpp)
target_link_libraries(csgray_tests PRIVATE csgray_cli_lib csgray_pipeline GTest::gtest GTest::gtest_main)
target_include_directories(csgray_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The mesh export tests read files back with VTK's own readers (STL, OBJ, PLY, .vtp).
find_package(VTK COMPONENTS IOGeometry IOPLY IOXML CommonCore CommonDataModel REQUIRED)
target_link_libraries(csgray_tests PRIVATE csgray_ground_truth csgray_mesh_export VTK::IOGeometry VTK::IOPLY VTK::IOXML
  VTK::CommonCore VTK::CommonDataModel)
# CLI tests run the real binary; examples are read from the source tree.
target_compile_definitions(csgray_tests PRIVATE
  CSGRAY_BINARY="$<TARGET_FILE:csgray>"
  CSGRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(csgray_tests csgray)

include(GoogleTest)
# Discovery at test time keeps configure fast; each TEST is its own ctest entry.
gtest_discover_tests(csgray_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The shared kernel assembled as a GLSL compute shader, for the offline compile check.
include(${CMAKE_SOURCE_DIR}/core/shared/kernel_files.cmake)
set(CSG_GLSL_CHECK ${CMAKE_CURRENT_BINARY_DIR}/csg_kernel_check.comp)
csgray_assemble_kernel(${CSG_GLSL_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/core/glsl_check_main.comp)
add_custom_target(csg_glsl_check DEPENDS ${CSG_GLSL_CHECK})
add_dependencies(csgray_tests csg_glsl_check)
target_compile_definitions(csgray_tests PRIVATE CSGRAY_GLSL_CHECK="${CSG_GLSL_CHECK}")
