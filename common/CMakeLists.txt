# rockfrac_common: what both render/ (PNG files) and app/ (every other output) need and
# neither may take from the other: writing a file whole without clobbering a device node.
add_library(rockfrac_common STATIC file_target.cpp)
target_link_libraries(rockfrac_common PUBLIC rockfrac_settings)
