# libFuzzer targets (clang only: -fsanitize=fuzzer). The top-level CMakeLists.txt compiles every
# library with -fsanitize=fuzzer-no-link,address,undefined when CSGRAY_FUZZ is on, so the
# importers are instrumented for coverage; only these executables get libFuzzer's main.
set(CSGRAY_FUZZ_TARGETS csg_reader_fuzz csgb_reader_fuzz json_reader_fuzz)
add_executable(csg_reader_fuzz csg_reader_fuzz.cpp)
target_link_libraries(csg_reader_fuzz PRIVATE csgray_openscad)
add_executable(csgb_reader_fuzz csgb_reader_fuzz.cpp)
target_link_libraries(csgb_reader_fuzz PRIVATE csgray_native)
add_executable(json_reader_fuzz json_reader_fuzz.cpp)
target_link_libraries(json_reader_fuzz PRIVATE csgray_native)
# The FreeCAD reader is optional here: it exists once importers/freecad/ is built.
if(TARGET csgray_freecad AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fcstd_reader_fuzz.cpp)
  add_executable(fcstd_reader_fuzz fcstd_reader_fuzz.cpp)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FUZZ_LIBZIP REQUIRED IMPORTED_TARGET libzip)  # the target writes zips itself
  target_link_libraries(fcstd_reader_fuzz PRIVATE csgray_freecad PkgConfig::FUZZ_LIBZIP)
  list(APPEND CSGRAY_FUZZ_TARGETS fcstd_reader_fuzz)
endif()
foreach(t ${CSGRAY_FUZZ_TARGETS})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${CSGRAY_FUZZ_TARGETS})

# The sanitized subset CI runs: the reader-level tests (fuzz regressions, limits, the .csg and
# .FCStd readers' error tests, flattening, the kernel) plus the optimizer's equivalence and
# determinism tests (its passes run in parallel over shared arrays), the oracle's and the
# single-hit property tests against it, all built with the fuzz targets' ASan + UBSan
# instrumentation from libraries this build compiles anyway. The CLI tests among them need the
# csgray binary, which this build does not make: run with --gtest_filter=-LimitsCli.*. The full
# sanitized suite is tools/sanitize.sh.
find_package(GTest)
if(GTest_FOUND AND TARGET fcstd_reader_fuzz)
  add_executable(sanitized_tests
    ${CMAKE_SOURCE_DIR}/tests/robustness/fuzz_regressions_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/robustness/limits_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/importers/openscad/csg_reader_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/importers/freecad/errors_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/importers/freecad/deep_documents_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/core/flatten_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/core/kernel_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/optimizer/optimizer_equivalence_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/optimizer/rotation_and_determinism_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/oracle/oracle_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/oracle/torus_oracle_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/property/single_hit_vs_oracle_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/property/torus_vs_oracle_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/test_helpers.cpp)
  target_include_directories(sanitized_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/tests/importers/freecad)
  target_compile_definitions(sanitized_tests PRIVATE CSGRAY_BINARY="csgray-not-built-here"
    CSGRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(sanitized_tests PRIVATE csgray_openscad csgray_native csgray_freecad csgray_optimizer
    csgray_oracle csgray_cpu_reference PkgConfig::FUZZ_LIBZIP GTest::gtest GTest::gtest_main)
endif()
