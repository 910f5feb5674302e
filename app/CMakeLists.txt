# The rockfrac executable and rockfrac_app_lib (everything but main(), so tests link it).
find_package(tomlplusplus 3.3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)  # summary.json (app/run/run_summary.cpp)
find_package(ZLIB REQUIRED)                # crc32 of checkpoint.bin (app/run/checkpoint.cpp)
# cpp-httplib for --serve (app/live/live_server.cpp): Debian ships it as a shared library whose
# header must see the same CPPHTTPLIB_*_SUPPORT macros it was built with; pkg-config has them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib>=0.11)

add_library(rockfrac_app_lib STATIC
  # app/sys/: files written whole, child processes, memory and disk
  sys/atomic_file.cpp
  sys/process.cpp
  sys/resources.cpp
  # app/config/: scenario and sweep files to validated configurations
  config/units.cpp
  config/toml_document.cpp
  config/scenario_config.cpp
  config/config_schema.cpp
  config/schema_table.cpp
  config/config_constraints.cpp
  config/schema_docs.cpp
  config/scenario.cpp
  config/scenario_values.cpp
  config/scenario_summary.cpp
  config/sweep.cpp
  config/memory_estimate.cpp
  config/nominal_strain.cpp
  # app/run/: the game loop of one run and everything it writes
  run/frame_schedule.cpp
  run/frame_files.cpp
  run/curves.cpp
  run/run_tracker.cpp
  run/checkpoint.cpp
  run/vtk_output.cpp
  run/frame_views.cpp
  run/progress.cpp
  run/animation.cpp
  run/run_summary.cpp
  run/hot_reload.cpp
  run/run_folder.cpp
  run/run_loop.cpp
  run/run_loop_start.cpp
  run/run_loop_steps.cpp
  run/run_loop_outputs.cpp
  run/run_loop_reload.cpp
  run/run_loop_finish.cpp
  # app/live/: live.json, live.png and the --serve web view
  live/live_view.cpp
  live/live_server.cpp
  live/live_page.cpp
  # app/study/: sweeps of runs and the report over them
  study/sweep_runner.cpp
  study/report_runs.cpp
  study/report_figures.cpp
  study/strengths_table.cpp
  study/report.cpp
  # app/cli/: the command line and the commands behind it (main.cpp is the executable's)
  cli/cli.cpp
  cli/commands.cpp
  cli/material_point_command.cpp
  cli/diff_command.cpp
)
target_link_libraries(rockfrac_app_lib
  PUBLIC rockfrac_settings rockfrac_engine rockfrac_render
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ZLIB::ZLIB
          PkgConfig::CPP_HTTPLIB)
target_compile_definitions(rockfrac_app_lib PRIVATE ROCKFRAC_VERSION="${PROJECT_VERSION}")

add_executable(rockfrac cli/main.cpp)
target_link_libraries(rockfrac PRIVATE rockfrac_app_lib)
