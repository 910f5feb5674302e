# The paper's strain-rate study (issue 7) at the paper's resolution, under the `long` label:
# the test reproduction.run makes it with scripts/reproduce.sh (40 min on 2 cores the
# first time; a second call keeps the complete runs and only remakes the report), and the
# checks read its outputs.
#   ctest --test-dir build -L long -R reproduction
set(ROCKFRAC_REPRODUCTION_DIR "${PROJECT_SOURCE_DIR}/runs/reproduction" CACHE PATH
    "Where scripts/reproduce.sh writes the strain-rate study that the long checks read")

add_test(NAME reproduction.run
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/reproduce.sh"
          --out "${ROCKFRAC_REPRODUCTION_DIR}" --build "${PROJECT_BINARY_DIR}")
set_tests_properties(reproduction.run PROPERTIES
  LABELS long TIMEOUT 28800 FIXTURES_SETUP reproduction)

rockfrac_add_test(reproduction_checks
  SOURCES reproduction_test.cpp
  LIBS rockfrac_app_lib
  LABELS long
  FIXTURE reproduction)
target_compile_definitions(reproduction_checks PRIVATE
  ROCKFRAC_REPRODUCTION_DIR="${ROCKFRAC_REPRODUCTION_DIR}")
