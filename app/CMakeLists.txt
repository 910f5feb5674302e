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
  config/calibration_targets.cpp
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
  run/animation_stream.cpp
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
  study/sweep_slots.cpp
  study/calibration_fit.cpp
  study/calibration_output.cpp
  study/calibration.cpp
  study/report_runs.cpp
  study/report_figures.cpp
  study/strengths_table.cpp
  study/report.cpp
  study/ensemble.cpp
  study/ensemble_figures.cpp
  study/ensemble_report.cpp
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

# The MPI sweep (`mpirun -np N rockfrac sweep`, app/study/sweep_mpi.h, docs/scaling.md): an
# optional dependency. Without MPI (libopenmpi-dev; scripts/install-deps.sh --with-mpi) or
# with -DROCKFRAC_MPI=OFF everything else builds and tests, and a sweep started by an MPI
# launcher is refused with that reason.
option(ROCKFRAC_MPI "Build the MPI sweep when MPI is found" ON)
set(ROCKFRAC_HAVE_MPI OFF CACHE INTERNAL "whether the MPI sweep is built (tests/ reads it)")
if(ROCKFRAC_MPI)
  # Debian's openmpi-bin (which tests/bench/peers/peer_bench.sh installs for LAMMPS) brings the
  # mpicxx wrapper without the headers (libopenmpi-dev), and FindMPI then stops the configure
  # with an error on their missing include path. So MPI is looked for only when the wrapper can
  # compile '#include <mpi.h>'.
  find_program(ROCKFRAC_MPI_WRAPPER NAMES mpicxx mpic++ mpiCC)
  set(rockfrac_mpi_headers OFF)
  if(ROCKFRAC_MPI_WRAPPER)
    set(rockfrac_mpi_probe "${CMAKE_CURRENT_BINARY_DIR}/mpi_header_probe.cpp")
    file(WRITE "${rockfrac_mpi_probe}" "#include <mpi.h>\nint main() { return 0; }\n")
    execute_process(COMMAND "${ROCKFRAC_MPI_WRAPPER}" -fsyntax-only "${rockfrac_mpi_probe}"
                    RESULT_VARIABLE rockfrac_mpi_probe_result OUTPUT_QUIET ERROR_QUIET)
    if(rockfrac_mpi_probe_result EQUAL 0)
      set(rockfrac_mpi_headers ON)
    endif()
  endif()
  if(rockfrac_mpi_headers)
    find_package(MPI COMPONENTS CXX)
  endif()
  if(rockfrac_mpi_headers AND MPI_CXX_FOUND)
    # An object library of its own, so that MPI's flags reach sweep_mpi.cpp only (and the
    # rest of the app keeps its ccache hits); the one define goes to sweep_runner.cpp.
    add_library(rockfrac_sweep_mpi OBJECT study/sweep_mpi.cpp)
    target_link_libraries(rockfrac_sweep_mpi PRIVATE rockfrac_settings rockfrac_engine
                          rockfrac_render MPI::MPI_CXX)
    target_sources(rockfrac_app_lib PRIVATE $<TARGET_OBJECTS:rockfrac_sweep_mpi>)
    target_link_libraries(rockfrac_app_lib PUBLIC ${MPI_CXX_LIBRARIES})
    set_source_files_properties(study/sweep_runner.cpp PROPERTIES
                                COMPILE_DEFINITIONS ROCKFRAC_HAVE_MPI=1)
    set(ROCKFRAC_HAVE_MPI ON CACHE INTERNAL "whether the MPI sweep is built (tests/ reads it)")
    set(ROCKFRAC_MPIEXEC "${MPIEXEC_EXECUTABLE}" CACHE INTERNAL "the MPI launcher of the tests")
    message(STATUS "rockfrac: the MPI sweep is built (${MPIEXEC_EXECUTABLE})")
  else()
    if(ROCKFRAC_MPI_WRAPPER AND NOT rockfrac_mpi_headers)
      message(STATUS "rockfrac: ${ROCKFRAC_MPI_WRAPPER} cannot include mpi.h (openmpi-bin "
                     "without libopenmpi-dev?): the MPI sweep is not built")
    endif()
    message(STATUS "rockfrac: MPI not found; sweeps run on one machine (install libopenmpi-dev "
                   "for mpirun -np N rockfrac sweep)")
  endif()
endif()

add_executable(rockfrac cli/main.cpp)
target_link_libraries(rockfrac PRIVATE rockfrac_app_lib)
