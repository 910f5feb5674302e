# Specimen generation: lattice and cuts, seeds, Voronoi grains, minerals, Weibull scatter.
target_sources(rockfrac_engine PRIVATE
  lattice.cpp
  specimen.cpp
)
