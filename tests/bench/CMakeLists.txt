# Tests of bench/ (registered with rockfrac_add_test).
