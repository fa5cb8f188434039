# optimizer: the paper's tree restructuring (positive form, treelet SAH, rotations). core only.
add_library(csgray_optimizer STATIC height.cpp one_shot.cpp optimize.cpp positive_form.cpp treelet_sah.cpp)
target_link_libraries(csgray_optimizer PUBLIC csgray_core)
