# GoogleTest suites. Each folder registers its own executables with rockfrac_add_test().
#
#   ctest --test-dir build -LE long   # the default suite (scripts/test.sh)
#   ctest --test-dir build -L long    # paper-resolution runs
find_package(GTest REQUIRED)
include(GoogleTest)

# The main of every test executable: it sets the environment the tests rely on
# (tests/support/test_main.cpp), so they behave the same under ctest and by hand.
add_library(rockfrac_test_main STATIC support/test_main.cpp)
target_link_libraries(rockfrac_test_main PUBLIC GTest::gtest rockfrac_settings OpenMP::OpenMP_CXX)
target_compile_definitions(rockfrac_test_main PUBLIC
  ROCKFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROCKFRAC_BINARY_DIR="${PROJECT_BINARY_DIR}")

# rockfrac_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <label>]
#                   [TIMEOUT <seconds>] [FIXTURE <name>])
# One label per executable (CMake 3.25's gtest_discover_tests cannot pass lists in
# PROPERTIES): unit (also run under the sanitizers in CI), verification, render, app,
# or long (paper-resolution runs, excluded from the default run). Default: unit.
function(rockfrac_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT;FIXTURE" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  list(LENGTH T_LABELS label_count)
  if(NOT label_count EQUAL 1)
    message(FATAL_ERROR "rockfrac_add_test(${name}): give exactly one label, not '${T_LABELS}'")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 900)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE rockfrac_settings rockfrac_test_main ${T_LIBS})
  set(fixture)
  if(T_FIXTURE)  # the tests need what the ctest test with FIXTURES_SETUP <name> makes
    set(fixture FIXTURES_REQUIRED ${T_FIXTURE})
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${T_LABELS} TIMEOUT ${T_TIMEOUT} ${fixture})
endfunction()

add_subdirectory(engine)
add_subdirectory(specimen)
add_subdirectory(materials)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(architecture)
add_subdirectory(reproduction)
add_subdirectory(bench)
add_subdirectory(fuzz)

# Every "docs/X.md §N" of the sources names a heading of docs/, and no source cites the
# specification outside the repository (issue 14): reads the tree, well under a second.
rockfrac_add_test(rockfrac_citations_test SOURCES citations_test.cpp)
