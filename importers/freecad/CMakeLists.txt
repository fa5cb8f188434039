# The FreeCAD .FCStd reader: libzip for the archive, pugixml for Document.xml, OpenCASCADE for
# the stored BRep shapes of everything that is not a Part primitive or boolean.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml REQUIRED)
# Debian's libocct-*-dev: TKBRep reads .brp, TKMesh tessellates, TKTopAlgo bounds and GProp.
find_package(OpenCASCADE REQUIRED)

add_library(csgray_freecad STATIC
  brep_cache.cpp
  brep_isolation.cpp
  brep_mesh_loader.cpp
  brep_pool.cpp
  fcstd_breps.cpp
  fcstd_archive.cpp
  fcstd_document.cpp
  fcstd_graph.cpp
  fcstd_look.cpp
  fcstd_reader.cpp
  fcstd_show.cpp
  part_primitives.cpp
)
# brep_cache.cpp only reads OCC_VERSION_HEX: the OCCT code itself is in libcsgray_occt.so.
target_include_directories(csgray_freecad SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(csgray_freecad PUBLIC csgray_core pugixml::pugixml PRIVATE PkgConfig::LIBZIP)

# libcsgray_occt.so: all of csgray's OCCT code (brep_occt_module.h), reading and tessellating
# BReps and the .FCStd writer's shapes, opened on first use so that the ~35k symbol bindings of
# OCCT's libraries are paid only by commands that meet a BRep. It links no csgray library:
# csgray's functions come from the executable (cmake/module_exports.list), so there is one copy
# of core's state. Built beside the executables, where the loader looks.
# The fuzz/sanitizer build links the same files in statically (CSGRAY_OCCT_LINKED): its targets
# instrument OCCT's callers in their own process, and a module would need the sanitizer and
# coverage runtimes exported from each of them.
if(CSGRAY_FUZZ)
  add_library(csgray_occt_reader STATIC brep_mesh.cpp)
  target_include_directories(csgray_occt_reader SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_definitions(csgray_occt_reader PUBLIC CSGRAY_OCCT_LINKED)
  target_link_libraries(csgray_occt_reader PUBLIC csgray_core PRIVATE TKBRep TKMesh TKTopAlgo TKGeomBase TKG3d TKMath TKernel)
  target_link_libraries(csgray_freecad PUBLIC csgray_occt_reader)
else()
  add_library(csgray_occt MODULE brep_mesh.cpp ${CMAKE_SOURCE_DIR}/exporters/freecad/brep_shape.cpp)
  target_include_directories(csgray_occt SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(csgray_occt PRIVATE TKBRep TKMesh TKTopAlgo TKGeomBase TKG3d TKMath TKernel TKPrim)
  set_target_properties(csgray_occt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # Every executable that reads .FCStd gets the module built with it.
  add_dependencies(csgray_freecad csgray_occt)
endif()
