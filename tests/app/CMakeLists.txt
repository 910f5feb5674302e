# Tests of app/ (registered with rockfrac_add_test).
rockfrac_add_test(app_tests
  SOURCES units_test.cpp schema_test.cpp scenario_test.cpp sweep_test.cpp cli_test.cpp
  LIBS rockfrac_app_lib)
target_compile_definitions(app_tests PRIVATE
  ROCKFRAC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROCKFRAC_EXECUTABLE="$<TARGET_FILE:rockfrac>")
add_dependencies(app_tests rockfrac)
