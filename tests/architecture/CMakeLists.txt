# The include rules of docs/architecture.md, read from the sources (no library linked: the
# test reads files under ROCKFRAC_SOURCE_DIR).
rockfrac_add_test(include_rules_test SOURCES include_rules_test.cpp)
