# Tests of materials/ (registered with rockfrac_add_test).
