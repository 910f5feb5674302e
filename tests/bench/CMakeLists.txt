# Benchmarks (plain executables, not ctest): results go to docs/performance.md.

# SPH step throughput: the elastic 12,281-particle disc, 1 and 2 threads.
add_executable(rockfrac_bench_step step_bench.cpp)
target_link_libraries(rockfrac_bench_step PRIVATE rockfrac_settings rockfrac_engine)

# Specimen generation: N1 polycrystal plus the disc and block cuts (target < 1 s).
add_executable(rockfrac_bench_specimen specimen_bench.cpp)
target_link_libraries(rockfrac_bench_specimen PRIVATE rockfrac_settings rockfrac_engine)

# Material update cost per particle (elastic early-out, plastic return, tension cut).
add_executable(rockfrac_bench_material material_bench.cpp)
target_link_libraries(rockfrac_bench_material PRIVATE rockfrac_settings rockfrac_engine)

# Frame cost of render/ (issue 5): render with overlay, PNG encode off the main thread.
add_executable(rockfrac_bench_render render_bench.cpp)
target_link_libraries(rockfrac_bench_render PRIVATE rockfrac_settings rockfrac_render)

# What --serve costs a run (issue 16): unserved, served, served with 50 polling clients,
# interleaved; runs the rockfrac executable.
find_package(nlohmann_json 3.11 REQUIRED)
add_executable(rockfrac_bench_serve serve_bench.cpp)
target_link_libraries(rockfrac_bench_serve PRIVATE rockfrac_settings PkgConfig::CPP_HTTPLIB
                      nlohmann_json::nlohmann_json)
target_compile_definitions(rockfrac_bench_serve PRIVATE
  ROCKFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROCKFRAC_EXECUTABLE="$<TARGET_FILE:rockfrac>")
add_dependencies(rockfrac_bench_serve rockfrac)

# What the live view's observer (live.json, live.png, the --serve hand-over) costs the loop's
# thread per frame, in-process.
add_executable(rockfrac_bench_live_view live_view_bench.cpp)
target_link_libraries(rockfrac_bench_live_view PRIVATE rockfrac_app_lib)
target_compile_definitions(rockfrac_bench_live_view PRIVATE ROCKFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
