# The rockfrac executable and rockfrac_app_lib (everything but main(), so tests link it).
find_package(tomlplusplus 3.3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)  # summary.json (app/run_summary.cpp)

add_library(rockfrac_app_lib STATIC
  units.cpp
  toml_document.cpp
  scenario_config.cpp
  config_schema.cpp
  config_constraints.cpp
  schema_docs.cpp
  resources.cpp
  scenario.cpp
  scenario_summary.cpp
  sweep.cpp
  cli.cpp
  atomic_file.cpp
  process.cpp
  frame_schedule.cpp
  curves.cpp
  run_tracker.cpp
  checkpoint.cpp
  vtk_output.cpp
  frame_views.cpp
  progress.cpp
  animation.cpp
  run_summary.cpp
  hot_reload.cpp
  run_loop.cpp
  sweep_runner.cpp
  report_runs.cpp
  report_figures.cpp
  report.cpp
  commands.cpp
  material_point_command.cpp
)
target_link_libraries(rockfrac_app_lib
  PUBLIC rockfrac_settings rockfrac_engine rockfrac_render
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(rockfrac_app_lib PRIVATE ROCKFRAC_VERSION="${PROJECT_VERSION}")

add_executable(rockfrac main.cpp)
target_link_libraries(rockfrac PRIVATE rockfrac_app_lib)
