# Specimen generation: lattice and cuts, seeds, Voronoi grains, minerals, Weibull scatter.
target_sources(rockfrac_engine PRIVATE
  arrangement.cpp
  assignment.cpp
  lattice.cpp
  minerals.cpp
  point_grid.cpp
  seeds.cpp
  specimen.cpp
  specimen_io.cpp
  weibull.cpp
)

# CGAL stays in voronoi_cgal.cpp behind the CGAL-free voronoi.h (tooling.md 4): linked
# PRIVATE, so -frounding-math and the Boost/GMP includes reach no other translation unit.
find_package(CGAL REQUIRED)
add_library(rockfrac_voronoi STATIC voronoi_cgal.cpp)
target_link_libraries(rockfrac_voronoi PRIVATE rockfrac_settings CGAL::CGAL)
target_link_libraries(rockfrac_engine PRIVATE rockfrac_voronoi)
