# The rockfrac executable and rockfrac_app_lib (everything but main(), so tests link it).
find_package(tomlplusplus 3.3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)  # summary.json (app/run_summary.cpp)
find_package(ZLIB REQUIRED)                # crc32 of checkpoint.bin (app/checkpoint.cpp)
# cpp-httplib for --serve (app/live_server.cpp): Debian ships it as a shared library whose
# header must see the same CPPHTTPLIB_*_SUPPORT macros it was built with; pkg-config has them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib>=0.11)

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
  run_folder.cpp
  run_loop.cpp
  run/frame_files.cpp
  live_view.cpp
  live_server.cpp
  live_page.cpp
  sweep_runner.cpp
  study/strengths_table.cpp
  report_runs.cpp
  report_figures.cpp
  report.cpp
  commands.cpp
  material_point_command.cpp
)
target_link_libraries(rockfrac_app_lib
  PUBLIC rockfrac_settings rockfrac_engine rockfrac_render
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ZLIB::ZLIB
          PkgConfig::CPP_HTTPLIB)
target_compile_definitions(rockfrac_app_lib PRIVATE ROCKFRAC_VERSION="${PROJECT_VERSION}")

add_executable(rockfrac main.cpp)
target_link_libraries(rockfrac PRIVATE rockfrac_app_lib)
