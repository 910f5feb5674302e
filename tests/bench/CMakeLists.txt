# Benchmarks (plain executables, not ctest): results go to docs/performance.md.

# Specimen generation: N1 polycrystal plus the disc and block cuts (target < 1 s).
add_executable(rockfrac_bench_specimen specimen_bench.cpp)
target_link_libraries(rockfrac_bench_specimen PRIVATE rockfrac_settings rockfrac_engine)
