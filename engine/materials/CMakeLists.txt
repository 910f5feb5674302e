# Constitutive models, registered by name in registry.cpp.
target_sources(rockfrac_engine PRIVATE
  registry.cpp
  elastic.cpp
  utss.cpp
  utss_damage.cpp
  tensile_crack.cpp
  utss_tensile_damage.cpp
  material_point.cpp
)
