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
