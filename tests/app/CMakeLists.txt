# Tests of app/ (registered with rockfrac_add_test), in folders that mirror its rooms
# (config/, sys/, cli/, run/, study/, live/); support/ holds the helpers they share.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(ZLIB REQUIRED)  # checkpoint_file_test reseals edited payloads

# Configuration, CLI and output building blocks: no GL context, one short solver run (unit).
rockfrac_add_test(app_tests
  SOURCES config/units_test.cpp config/schema_test.cpp config/scenario_test.cpp
          config/sweep_test.cpp config/calibration_targets_test.cpp config/input_limits_test.cpp
          config/presets_test.cpp
          sys/resources_test.cpp
          sys/process_test.cpp
          cli/cli_test.cpp run/outputs_test.cpp run/tracker_test.cpp run/animation_stream_test.cpp
          run/checkpoint_file_test.cpp run/output_targets_test.cpp study/report_test.cpp
          study/ensemble_test.cpp study/sweep_slots_test.cpp study/calibration_fit_test.cpp
          cli/diff_command_test.cpp
  LIBS rockfrac_app_lib ZLIB::ZLIB)
target_compile_definitions(app_tests PRIVATE
  ROCKFRAC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROCKFRAC_EXECUTABLE="$<TARGET_FILE:rockfrac>")
add_dependencies(app_tests rockfrac)

# A test of the game loop that may start the rockfrac binary (ROCKFRAC_EXECUTABLE) as a child.
function(rockfrac_add_loop_test name)
  cmake_parse_arguments(L "" "LABEL" "SOURCES;DEFINES" ${ARGN})
  rockfrac_add_test(${name}
    SOURCES ${L_SOURCES}
    LIBS rockfrac_app_lib nlohmann_json::nlohmann_json
    LABELS ${L_LABEL})
  target_compile_definitions(${name} PRIVATE
    ROCKFRAC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROCKFRAC_EXECUTABLE="$<TARGET_FILE:rockfrac>"
    ${L_DEFINES})
  add_dependencies(${name} rockfrac)
endfunction()

# The game loop and the commands: small solver runs, frames through OSMesa, the executable
# as a child process (seconds each).
rockfrac_add_loop_test(app_loop_tests
  SOURCES run/run_end_to_end_test.cpp run/hot_reload_test.cpp run/checkpoint_test.cpp
          run/faults_test.cpp run/signals_test.cpp run/signal_moments_test.cpp
          run/run_folder_test.cpp cli/commands_test.cpp
  DEFINES ROCKFRAC_SIGNAL_MOMENTS=4 ROCKFRAC_SIGNAL_MOMENTS_SUITE=SignalMoments
  LABEL app)

# The MPI sweep (issue 15, acceptance 2): serial and `mpirun -np 2` give the same state hashes,
# also after a rank is killed midway and the sweep run again; only when CMake found MPI.
if(ROCKFRAC_HAVE_MPI)
  rockfrac_add_loop_test(app_sweep_mpi_tests
    SOURCES study/sweep_mpi_test.cpp
    DEFINES ROCKFRAC_MPIEXEC="${ROCKFRAC_MPIEXEC}"
    LABEL app)
endif()

# SIGINT and SIGTERM at 20 random moments of a small run (issue 13, acceptance 4; ~2 min):
# excluded from the default suite, which runs 4 of the moments (app_loop_tests).
rockfrac_add_loop_test(app_signal_moments_test
  SOURCES run/signal_moments_test.cpp
  DEFINES ROCKFRAC_SIGNAL_MOMENTS=20 ROCKFRAC_SIGNAL_MOMENTS_SUITE=SignalMomentsLong
  LABEL long)

# The live view (issue 16): live.json/live.png, the --serve routes through an HTTP client,
# the same state with and without --serve, the page in headless Chromium (skipped without
# one); the executable as a child process, about a minute in all.
rockfrac_add_test(app_live_tests
  SOURCES live/live_view_test.cpp
  LIBS rockfrac_app_lib nlohmann_json::nlohmann_json PkgConfig::CPP_HTTPLIB
  LABELS app)
target_compile_definitions(app_live_tests PRIVATE
  ROCKFRAC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROCKFRAC_EXECUTABLE="$<TARGET_FILE:rockfrac>")
add_dependencies(app_live_tests rockfrac)

# The README's main job at paper resolution (~40 s): excluded from the default suite.
rockfrac_add_loop_test(app_paper_run_test SOURCES run/paper_run_test.cpp LABEL long)
