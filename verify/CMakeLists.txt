# verify: opens a converted file in the real program that will read it (freecadcmd for .FCStd,
# openscad for .csg/.scad), so `convert --verify` publishes only files those programs accept.
# core and the .scad importer (which already runs openscad); nlohmann for freecadcmd's report.
find_package(nlohmann_json REQUIRED)
add_library(csgray_verify STATIC freecad_check.cpp openscad_check.cpp)
target_link_libraries(csgray_verify PUBLIC csgray_core PRIVATE csgray_openscad nlohmann_json::nlohmann_json)
