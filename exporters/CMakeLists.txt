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
  freecad/brep_shape.cpp
  freecad/document_xml.cpp
  freecad/fcstd_objects.cpp
  freecad/fcstd_writer.cpp
  freecad/placement.cpp
  freecad/zip_archive.cpp
)
target_include_directories(csgray_freecad_export SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(csgray_freecad_export PUBLIC csgray_exporters PRIVATE csgray_geometry TKernel TKMath TKG3d TKBRep TKTopAlgo TKPrim
  PkgConfig::CSGRAY_LIBZIP pugixml::pugixml)

# Mesh formats (STL, OFF, OBJ, PLY) for evaluated meshes; .vtp through VTK's XML writer, which
# stays in its own small library so nothing else compiles against VTK.
find_package(VTK COMPONENTS IOXML CommonCore CommonDataModel REQUIRED)
add_library(csgray_mesh_vtp STATIC mesh/vtp_writer.cpp)
target_link_libraries(csgray_mesh_vtp PUBLIC csgray_core PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
add_library(csgray_mesh_export STATIC mesh/mesh_writer.cpp)
target_link_libraries(csgray_mesh_export PUBLIC csgray_core PRIVATE csgray_mesh_vtp)
