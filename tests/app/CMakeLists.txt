# Tests of app/ (registered with rockfrac_add_test).
rockfrac_add_test(app_tests
  SOURCES units_test.cpp
  LIBS rockfrac_app_lib)
