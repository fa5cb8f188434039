# The OpenSCAD .csg reader: lexer -> statement stream -> csgray::Tree.
add_library(csgray_openscad STATIC
  color_names.cpp
  csg_arguments.cpp
  csg_builder.cpp
  csg_lexer.cpp
  csg_nodes.cpp
  csg_parser.cpp
  csg_reader.cpp
  off_reader.cpp
  openscad_stl_export.cpp
  scad_runner.cpp
  stl_reader.cpp
  subtree.cpp
  subtree_eval.cpp
  subtree_evaluation.cpp
  subtree_scan.cpp
  subtree_disk_cache.cpp
  openscad_run.cpp
  torus_pattern.cpp
)
target_link_libraries(csgray_openscad PUBLIC csgray_core csgray_geometry)
