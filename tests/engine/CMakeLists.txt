# Tests of engine/ (registered with rockfrac_add_test).
