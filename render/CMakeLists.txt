# rockfrac_render: offscreen GL (OSMesa), shaders, ImGui overlay, PNG, image diff.
# Never includes engine/ headers and links no engine code (style-anchors.md R10).
#
# Only libOSMesa provides GL: never add OpenGL::GL / libGL, whose glvnd stubs would turn
# every GL call into a silent no-op (tooling.md section 2).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # PkgConfig::OSMESA (-lOSMesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)    # PkgConfig::IMGUI (-limgui -lstb)
find_package(PNG REQUIRED)                                 # PNG::PNG
find_package(ZLIB REQUIRED)                                # chunk CRCs of PNGs read (png_io.cpp)
find_package(Threads REQUIRED)

add_subdirectory(${PROJECT_SOURCE_DIR}/third_party/imgui_backend
                 ${CMAKE_CURRENT_BINARY_DIR}/imgui_backend)

# Embed shaders/*.vert|frag as raw strings: shader_source_<file name with _ for .>.
set(ROCKFRAC_SHADERS field.vert field.frag)
set(ROCKFRAC_SHADER_DEFINITIONS "")
foreach(shader IN LISTS ROCKFRAC_SHADERS)
  set(shader_path ${PROJECT_SOURCE_DIR}/shaders/${shader})
  file(READ ${shader_path} shader_text)
  string(MAKE_C_IDENTIFIER ${shader} shader_id)
  string(APPEND ROCKFRAC_SHADER_DEFINITIONS
    "inline constexpr const char shader_source_${shader_id}[] = R\"rockfrac_glsl(${shader_text})rockfrac_glsl\";\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${shader_path})
endforeach()
configure_file(embedded_shaders.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/render/embedded_shaders.h @ONLY)

add_library(rockfrac_render STATIC
  async_renderer.cpp
  colormap.cpp
  colormap_tables.cpp
  figures.cpp
  format.cpp
  frame_writer.cpp
  gl_context_osmesa.cpp
  gl_program.cpp
  image_diff.cpp
  imgui_layer.cpp
  png_io.cpp
  file_target.cpp
  renderer.cpp
  splat.cpp
  view.cpp
)
target_include_directories(rockfrac_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rockfrac_render
  PUBLIC rockfrac_settings PNG::PNG Threads::Threads
  PRIVATE ZLIB::ZLIB rockfrac_imgui_backend PkgConfig::IMGUI PkgConfig::OSMESA)
