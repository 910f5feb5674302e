# Tests of bench/ (registered with rockfrac_add_test).

# Frame cost of render/ (issue 5). Not a ctest: run by hand, record in docs/performance.md.
add_executable(rockfrac_bench_render render_bench.cpp)
target_link_libraries(rockfrac_bench_render PRIVATE rockfrac_settings rockfrac_render)
