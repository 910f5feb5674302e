# Tests of specimen/ (registered with rockfrac_add_test).
rockfrac_add_test(specimen_tests
  SOURCES
    arrangement_test.cpp
    assignment_test.cpp
    minerals_test.cpp
    seeds_test.cpp
    specimen_io_test.cpp
    specimen_test.cpp
    voronoi_test.cpp
    weibull_test.cpp
  LIBS rockfrac_engine)
