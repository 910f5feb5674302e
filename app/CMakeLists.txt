# The rockfrac executable and rockfrac_app_lib (everything but main(), so tests link it).
add_library(rockfrac_app_lib STATIC
  units.cpp
)
target_link_libraries(rockfrac_app_lib PUBLIC rockfrac_settings rockfrac_engine)
