# The paper's strain-rate study (issue 7) at the paper's resolution, under the `long` label:
# the test reproduction.run makes it with scripts/reproduce.sh, on the default granite since
# issue 11 (hours on 2 cores the first time: its quasi-static block alone runs to ~6 times the
# strain of the paper preset's, docs/reproduction.md; a second call keeps the complete runs and
# only remakes the report), and the checks read its outputs. The paper preset's study
# (reproduce.sh --preset paper, 40 min) is not a fixture here: docs/reproduction.md has it.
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

# scripts/compare_studies.py (the side-by-side tables of docs/reproduction.md) on the copies of
# the dx = 1 mm reports kept in docs/: the paper preset's and the default's 200 /s disc strengths.
add_test(NAME compare_studies.script
  COMMAND python3 "${PROJECT_SOURCE_DIR}/scripts/compare_studies.py"
          "${PROJECT_SOURCE_DIR}/docs/images/reproduction_1mm/paper_"
          "${PROJECT_SOURCE_DIR}/docs/images/reproduction_1mm/default_")
set_tests_properties(compare_studies.script PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "[|] brazilian [|] 200 [|] 15[.]54 / [*][*]60[.]08[*][*] [|]")
