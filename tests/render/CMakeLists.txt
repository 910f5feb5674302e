# Tests of render/ (registered with rockfrac_add_test).
