# Tests of specimen/ (registered with rockfrac_add_test).
