# render: abstract scene from a world state (pure) -> OSMesa GL -> pixels -> PNG / MP4.
# Depends on sim only. GL comes from libOSMesa alone: linking libGL/libOpenGL before it on
# Debian 12 routes the gl* calls to glvnd's context-less dispatch and every frame is blank.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

add_library(trackcover_render
  src/color.cpp
  src/density_grid.cpp
  src/heatmap.cpp
  src/scene.cpp
  src/plot_axes.cpp
  src/frame_state.cpp
  src/map_panel.cpp
  src/frame_scene.cpp
  src/figure_scenes.cpp
  src/frame_timing.cpp
  src/tessellate.cpp
  src/glyph_atlas.cpp
  src/offscreen_renderer.cpp
  src/png_writer.cpp
  src/video_encoder.cpp
  src/allocator_tuning.cpp
)
target_include_directories(trackcover_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>$<INSTALL_INTERFACE:include>
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(trackcover_render PUBLIC trackcover::sim
                                        PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype
                                                Threads::Threads $<BUILD_INTERFACE:trackcover_warnings>)
add_library(trackcover::render ALIAS trackcover_render)
