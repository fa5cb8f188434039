# pipeline: file -> Model -> backend. The one library the commands (cli/) and the tests use to
# load models, create renderers by name and save models; the format and backend tables live here.
add_library(csgray_pipeline STATIC
  backends.cpp
  input_formats.cpp
  model.cpp
  overlay_passes.cpp
  names.cpp
  openscad_backend.cpp
  paper_scenes.cpp
  save_model.cpp
  verified_save.cpp
)
target_link_libraries(csgray_pipeline PUBLIC csgray_core csgray_optimizer csgray_openscad csgray_oracle csgray_cpu_reference
  csgray_gpu csgray_native csgray_freecad csgray_exporters csgray_freecad_export csgray_scenes csgray_ground_truth
  csgray_mesh_export csgray_verify)
