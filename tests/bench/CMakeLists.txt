# Benchmarks (executables, not ctests). Results: docs/performance.md.
add_executable(rockfrac_bench_step step_bench.cpp)
target_link_libraries(rockfrac_bench_step PRIVATE rockfrac_engine)
