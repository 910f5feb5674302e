# Tests of bench/ (registered with rockfrac_add_test).

# Benchmarks are plain executables (not ctest tests); figures go to docs/performance.md.
add_executable(rockfrac_bench_material material_bench.cpp)
target_link_libraries(rockfrac_bench_material PRIVATE rockfrac_settings rockfrac_engine)
