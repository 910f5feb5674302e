# rockfrac_engine: the solver library. No GL, no ImGui; CGAL only behind
# engine/specimen/voronoi.h (built as rockfrac_voronoi, linked PRIVATE).
add_library(rockfrac_engine STATIC
  config.cpp
  state.cpp
  model.cpp
  neighbours.cpp
  stages.cpp
  step.cpp
  probes.cpp
  analysis.cpp
)
target_link_libraries(rockfrac_engine
  PUBLIC rockfrac_settings OpenMP::OpenMP_CXX)

add_subdirectory(materials)
add_subdirectory(specimen)
