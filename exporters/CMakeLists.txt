# Writers: csgray::Tree -> OpenSCAD .csg/.scad and POV-Ray scenes. core only.
add_library(csgray_exporters STATIC
  openscad/csg_writer.cpp
  povray/pov_writer.cpp
)
target_link_libraries(csgray_exporters PUBLIC csgray_core)

# .FCStd writer: Document.xml through pugixml, the archive through libzip, and OCCT for the
# BRep shapes of leaves no Part primitive can hold; OCCT stays inside this one library.
find_package(OpenCASCADE REQUIRED)
# libzip through pkg-config: Debian's libzip CMake package names tools (zipcmp) it does not ship.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CSGRAY_LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml REQUIRED)
add_library(csgray_freecad_export STATIC
  freecad/brep_shape_loader.cpp
  freecad/document_xml.cpp
  freecad/fcstd_objects.cpp
  freecad/fcstd_writer.cpp
  freecad/placement.cpp
  freecad/zip_archive.cpp
)
# OCCT itself is in libcsgray_occt.so (importers/freecad/CMakeLists.txt), opened on first use.
target_link_libraries(csgray_freecad_export PUBLIC csgray_exporters PRIVATE csgray_geometry
  PkgConfig::CSGRAY_LIBZIP pugixml::pugixml)
if(CSGRAY_FUZZ)  # linked in, as the reader's half (importers/freecad/CMakeLists.txt)
  add_library(csgray_occt_writer STATIC freecad/brep_shape.cpp)
  target_include_directories(csgray_occt_writer SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_definitions(csgray_occt_writer PUBLIC CSGRAY_OCCT_LINKED)
  target_link_libraries(csgray_occt_writer PUBLIC csgray_geometry PRIVATE TKernel TKMath TKG3d TKBRep TKTopAlgo TKPrim)
  target_link_libraries(csgray_freecad_export PUBLIC csgray_occt_writer)
else()
  add_dependencies(csgray_freecad_export csgray_occt)
endif()

# Mesh formats (STL, OFF, OBJ, PLY) for evaluated meshes; .vtp through VTK's XML writer, which
# stays in its own small library so nothing else compiles against VTK.
find_package(VTK COMPONENTS IOXML CommonCore CommonDataModel REQUIRED)
# libcsgray_vtp.so holds the VTK code (mesh/vtp_module.h), opened on the first .vtp write, so
# no other command maps VTK's libraries; like libcsgray_occt.so it takes csgray's own functions
# from the executable and is built beside it.
add_library(csgray_vtp MODULE mesh/vtp_module.cpp)
target_link_libraries(csgray_vtp PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
set_target_properties(csgray_vtp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_library(csgray_mesh_vtp STATIC mesh/vtp_writer.cpp)
target_link_libraries(csgray_mesh_vtp PUBLIC csgray_core)
add_dependencies(csgray_mesh_vtp csgray_vtp)
add_library(csgray_mesh_export STATIC mesh/mesh_writer.cpp)
target_link_libraries(csgray_mesh_export PUBLIC csgray_core PRIVATE csgray_mesh_vtp)
