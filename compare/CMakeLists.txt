# compare: per-pixel comparison of frames rendered by different backends (or of two versions of
# a model), diff heat maps and the report (report.json, index.html). `csgray compare` drives it.
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)

add_library(csgray_compare STATIC
  comparison.cpp
  edge_mask.cpp
  frame_diff.cpp
  heat_map.cpp
  png_reader.cpp
  report.cpp
  report_html.cpp
  report_json.cpp
  tolerance.cpp
)
target_link_libraries(csgray_compare PUBLIC csgray_core csgray_pipeline PRIVATE nlohmann_json::nlohmann_json PNG::PNG)
