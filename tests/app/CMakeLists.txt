# Tests of app/ (registered with rockfrac_add_test).
