# The rockfrac executable.
add_executable(rockfrac main.cpp)
target_link_libraries(rockfrac PRIVATE rockfrac_engine)
