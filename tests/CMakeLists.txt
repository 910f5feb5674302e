# GoogleTest suites. Each folder registers its own executables with rockfrac_add_test().
#
#   ctest --test-dir build            # the default (fast) suite
#   ctest --test-dir build -L long    # paper-resolution runs (long)
find_package(GTest REQUIRED)
include(GoogleTest)

# Environment every test runs in: deterministic llvmpipe, no shader cache in $HOME,
# passive OpenMP waits (tooling.md sections 2 and 7).
set(ROCKFRAC_TEST_ENV
  "LP_NUM_THREADS=2;MESA_SHADER_CACHE_DISABLE=true;OMP_WAIT_POLICY=passive;ROCKFRAC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# rockfrac_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>]
#                   [TIMEOUT <seconds>])
function(rockfrac_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE rockfrac_settings GTest::gtest GTest::gtest_main ${T_LIBS})
  if(NOT T_LABELS)
    set(T_LABELS fast)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  # The properties are set by a ctest include file rather than gtest_discover_tests
  # PROPERTIES: CMake 3.25's GoogleTest module flattens that list, so every ENVIRONMENT
  # entry after the first became a property name and LABELS was lost (ctest -L fast found
  # nothing). The include file runs after the discovered tests are defined.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS)
  set(properties_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  file(WRITE "${properties_file}"
    "foreach(test_name IN LISTS ${name}_TESTS)\n"
    "  set_tests_properties(\"\${test_name}\" PROPERTIES\n"
    "    ENVIRONMENT \"${ROCKFRAC_TEST_ENV}\" LABELS \"${T_LABELS}\" TIMEOUT ${T_TIMEOUT})\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${properties_file}")
endfunction()

add_subdirectory(engine)
add_subdirectory(specimen)
add_subdirectory(materials)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(bench)
