# Engine tests (issue 2 acceptance points). `unit`: fast enough to also run under the
# sanitizers in CI; `verification`: closed-form checks at paper resolution (seconds each).
rockfrac_add_test(rockfrac_engine_unit_tests
  SOURCES kernel_test.cpp neighbours_test.cpp conservation_test.cpp rotation_test.cpp
          specimen_counts_test.cpp determinism_test.cpp analysis_test.cpp
          discretisation_test.cpp tension_test.cpp gap_onset_test.cpp kernel_correction_test.cpp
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
