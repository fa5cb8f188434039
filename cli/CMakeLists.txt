# cli: the csgray executable; ties importers, core and the backends together.
add_library(csgray_cli_lib STATIC bench_command.cpp info_command.cpp peak_memory.cpp fidelity_option.cpp limits_option.cpp load_model.cpp renderer_factory.cpp render_command.cpp vector_option.cpp
  convert_command.cpp paper_scene.cpp save_model.cpp scene_command.cpp view_command.cpp
  camera_options.cpp compare_command.cpp scad_options.cpp verified_save.cpp)
target_link_libraries(csgray_cli_lib PUBLIC csgray_core csgray_optimizer csgray_openscad csgray_oracle csgray_cpu_reference csgray_gpu csgray_viewer
  csgray_native csgray_freecad csgray_exporters csgray_freecad_export csgray_scenes csgray_compare
  csgray_ground_truth csgray_mesh_export csgray_verify)

add_executable(csgray main.cpp)
target_link_libraries(csgray PRIVATE csgray_cli_lib)
