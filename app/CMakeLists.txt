# The rockfrac executable and rockfrac_app_lib (everything but main(), so tests link it).
find_package(tomlplusplus 3.3 REQUIRED)

add_library(rockfrac_app_lib STATIC
  units.cpp
  toml_document.cpp
  scenario_config.cpp
  config_schema.cpp
  config_constraints.cpp
  schema_docs.cpp
  scenario.cpp
  scenario_summary.cpp
  sweep.cpp
  cli.cpp
)
target_link_libraries(rockfrac_app_lib
  PUBLIC rockfrac_settings rockfrac_engine
  PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(rockfrac_app_lib PRIVATE ROCKFRAC_VERSION="${PROJECT_VERSION}")

add_executable(rockfrac main.cpp)
target_link_libraries(rockfrac PRIVATE rockfrac_app_lib rockfrac_render)
