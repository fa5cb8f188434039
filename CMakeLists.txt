cmake_minimum_required(VERSION 3.20)
# VTK (a later mesh writer) needs the C language enabled as well.
project(csgray VERSION 0.4.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

option(CSGRAY_BUILD_TESTS "Build the test suite" ON)
# libFuzzer targets in fuzz/ (clang only; fuzz/build.sh configures build-fuzz with it). Every
# library is then instrumented for coverage and checked by ASan+UBSan.
option(CSGRAY_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(CSGRAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CSGRAY_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang, see fuzz/README.md")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every component includes by path from the repository root: "core/tree.h".
include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(core)
# OCCT and VTK live in modules opened on first use (core/module_loader.h): a module finds csgray's
# own functions in the executable, so every executable that links core exports them (only
# csgray's namespace: the list keeps std:: and third-party symbols internal).
target_link_options(csgray_core INTERFACE
  "$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:LINKER:--dynamic-list=${CMAKE_SOURCE_DIR}/cmake/module_exports.list>")
add_subdirectory(geometry)
add_subdirectory(optimizer)
add_subdirectory(cpu_reference)
add_subdirectory(gpu_renderer)
add_subdirectory(oracle)
add_subdirectory(importers)
add_subdirectory(exporters)
add_subdirectory(verify)
add_subdirectory(scenes)
add_subdirectory(ground_truth)
add_subdirectory(pipeline)
add_subdirectory(compare)
add_subdirectory(cli)
if(CSGRAY_FUZZ)
  add_subdirectory(fuzz)
endif()
if(CSGRAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
