# Tests of render/ (registered with rockfrac_add_test).
#
# Goldens live in tests/golden/ with the GL_RENDERER / GL_VERSION they were made with
# (tests/golden/renderer.txt). Regenerate them after an intended change with
#   cmake --build build --target update_goldens
# and look at the new PNGs before committing them (docs/rendering.md, "Golden images").

find_package(ZLIB REQUIRED)  # png_io_test forges IHDR chunks with correct CRCs

add_library(rockfrac_render_test_scenes STATIC render_scenes.cpp specimen_scenes.cpp)
target_link_libraries(rockfrac_render_test_scenes
  PUBLIC rockfrac_settings rockfrac_render rockfrac_engine)

# Renders one scene in a fresh process (thread-count invariance, docs/images).
add_executable(rockfrac_render_snapshot render_snapshot_main.cpp)
target_link_libraries(rockfrac_render_snapshot PRIVATE rockfrac_settings rockfrac_render_test_scenes)

rockfrac_add_test(render_cpu_test
  SOURCES colormap_test.cpp format_test.cpp splat_test.cpp image_diff_test.cpp png_io_test.cpp
          frame_writer_test.cpp
  LIBS rockfrac_render ZLIB::ZLIB)

rockfrac_add_test(render_image_test
  SOURCES analytic_image_test.cpp overlay_test.cpp async_renderer_test.cpp
  LIBS rockfrac_render rockfrac_render_test_scenes
  LABELS render)

rockfrac_add_test(render_thread_invariance_test
  SOURCES thread_invariance_test.cpp
  LIBS rockfrac_render
  LABELS render)
target_compile_definitions(render_thread_invariance_test PRIVATE
  ROCKFRAC_SNAPSHOT_EXE="$<TARGET_FILE:rockfrac_render_snapshot>")
add_dependencies(render_thread_invariance_test rockfrac_render_snapshot)

rockfrac_add_test(render_golden_test
  SOURCES golden_image_test.cpp
  LIBS rockfrac_render rockfrac_render_test_scenes
  LABELS render)

# Rewrites tests/golden/*.png and tests/golden/renderer.txt from the current renderer.
add_custom_target(update_goldens
  COMMAND ${CMAKE_COMMAND} -E env ROCKFRAC_UPDATE_GOLDENS=1 LP_NUM_THREADS=2
          MESA_SHADER_CACHE_DISABLE=true ROCKFRAC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:render_golden_test> --gtest_filter=Golden.MatchesStoredImage
  DEPENDS render_golden_test
  COMMENT "Regenerating tests/golden/*.png (look at them before committing)")
