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
  # The environment is set after discovery from a TEST_INCLUDE_FILES script: passed through
  # gtest_discover_tests(PROPERTIES ENVIRONMENT ...) the ';'-separated list is split into
  # separate arguments (CMake 3.25, however it is escaped), so only the first variable is
  # set and the property/value pairs after it, LABELS included, are lost.
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    TEST_LIST ${name}_TESTS
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  set(env_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_environment.cmake")
  file(WRITE "${env_script}"
    "if(${name}_TESTS)\n"
    "  set_tests_properties(\${${name}_TESTS} PROPERTIES ENVIRONMENT [==[${ROCKFRAC_TEST_ENV}]==])\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${env_script}")
endfunction()

add_subdirectory(engine)
add_subdirectory(specimen)
add_subdirectory(materials)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(bench)
