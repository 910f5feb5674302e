# Tests of materials/ (registered with rockfrac_add_test).
rockfrac_add_test(rockfrac_materials_test
  SOURCES utss_test.cpp utss_damage_test.cpp material_point_test.cpp tensile_crack_test.cpp
          elastic_screen_test.cpp
  LIBS rockfrac_engine)
