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
  brep_mesh.cpp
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
target_include_directories(csgray_freecad SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(csgray_freecad PUBLIC csgray_core pugixml::pugixml
  PRIVATE PkgConfig::LIBZIP TKBRep TKMesh TKTopAlgo TKGeomBase TKG3d TKMath TKernel)
