# Engine tests (issue 2 acceptance points). `unit`: fast enough to also run under the
# sanitizers in CI; `verification`: closed-form checks at paper resolution (seconds each).
rockfrac_add_test(rockfrac_engine_unit_tests
  SOURCES kernel_test.cpp neighbours_test.cpp conservation_test.cpp rotation_test.cpp
          specimen_counts_test.cpp determinism_test.cpp analysis_test.cpp
          discretisation_test.cpp tension_test.cpp gap_onset_test.cpp kernel_correction_test.cpp
          whole_rows_test.cpp
  LIBS rockfrac_engine
  LABELS unit)
rockfrac_add_test(rockfrac_engine_verification_tests
  SOURCES wave_test.cpp platen_loading_test.cpp brazilian_contact_test.cpp
  LIBS rockfrac_engine
  LABELS verification)
# Own executable: it replaces the global operator new.
rockfrac_add_test(rockfrac_allocation_tests SOURCES allocation_test.cpp LIBS rockfrac_engine
  LABELS unit)
# The damage model in SPH (issue 4 acceptance 5-6), coarse lattice.
rockfrac_add_test(rockfrac_damage_sph_tests SOURCES damage_sph_test.cpp LIBS rockfrac_engine
  LABELS verification)
# The same at the paper's resolution, and the polycrystal disc (issue 4 acceptance 6-7).
rockfrac_add_test(rockfrac_damage_sph_long_tests SOURCES damage_sph_long_test.cpp
  LIBS rockfrac_engine LABELS long TIMEOUT 3600)
# Issue 10 acceptance 4: the closed-form checks with each pair-sum option on (paper resolution).
rockfrac_add_test(rockfrac_kernel_option_checks SOURCES kernel_option_checks_test.cpp
  LIBS rockfrac_engine LABELS long TIMEOUT 3600)

# scripts/lattice_modes.py (docs/discretisation.md, "Why the zig-zag mode grows"): under the block's
# peak compression no wave of the square lattice at h = 1.21 dx grows, and at 1.3 dx the
# checkerboard does, with the first moments of CubicSplineKernel.SquareLatticeFirstMomentIsTheStabilityScripts.
add_test(NAME lattice_modes.script
  COMMAND python3 "${PROJECT_SOURCE_DIR}/scripts/lattice_modes.py" --samples 50 --ratios 1.21,1.3)
set_tests_properties(lattice_modes.script PROPERTIES LABELS verification
  PASS_REGULAR_EXPRESSION
  "[|] 1[.]21 [|] 20 [|] [+]0[.]000e[+]00 [|] - [|] 0[.]0000 [|] 0[.]000 [|] [+]0[.]0[0-9]+ [|] 0[.]9927 [|].*[|] 1[.]3 [|] 20 [|] -2[.]337e-04 [|] [(]1[.]000, 1[.]000[)] [|] [0-9.]+ [|] [0-9.]+ [|] -0[.]0779 [|] 1[.]0105 [|]")
