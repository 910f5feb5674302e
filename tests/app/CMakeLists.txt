# Tests of app/ (registered with rockfrac_add_test).
find_package(nlohmann_json 3.11 REQUIRED)

# Configuration, CLI and output building blocks: no GL context, one short solver run (unit).
rockfrac_add_test(app_tests
  SOURCES units_test.cpp schema_test.cpp scenario_test.cpp sweep_test.cpp cli_test.cpp
          outputs_test.cpp tracker_test.cpp report_test.cpp input_limits_test.cpp
          resources_test.cpp
  LIBS rockfrac_app_lib)
target_compile_definitions(app_tests PRIVATE
  ROCKFRAC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROCKFRAC_EXECUTABLE="$<TARGET_FILE:rockfrac>")
add_dependencies(app_tests rockfrac)

# The game loop and the commands: small solver runs, frames through OSMesa, the executable
# as a child process (seconds each).
rockfrac_add_test(app_loop_tests
  SOURCES run_end_to_end_test.cpp hot_reload_test.cpp checkpoint_test.cpp faults_test.cpp
          commands_test.cpp
  LIBS rockfrac_app_lib nlohmann_json::nlohmann_json
  LABELS app)
target_compile_definitions(app_loop_tests PRIVATE
  ROCKFRAC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROCKFRAC_EXECUTABLE="$<TARGET_FILE:rockfrac>")
add_dependencies(app_loop_tests rockfrac)

# The README's main job at paper resolution (~40 s): excluded from the default suite.
rockfrac_add_test(app_paper_run_test
  SOURCES paper_run_test.cpp
  LIBS rockfrac_app_lib nlohmann_json::nlohmann_json
  LABELS long)
target_compile_definitions(app_paper_run_test PRIVATE
  ROCKFRAC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROCKFRAC_EXECUTABLE="$<TARGET_FILE:rockfrac>")
add_dependencies(app_paper_run_test rockfrac)
