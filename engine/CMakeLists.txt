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

# The pair loops take the square roots of four pairs in one instruction (stages.cpp
# four_pair_terms). GCC emits sqrtpd only when std::sqrt need not set errno; the roots are the
# same correctly rounded IEEE values either way, and the solver never reads errno.
set_source_files_properties(stages.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
