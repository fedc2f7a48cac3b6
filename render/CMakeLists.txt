# render: OSMesa off-screen renderer, PNG frames, video. The only module that includes GL.
add_library(cac_render
  camera.cpp
  edge_boxes.cpp
  episode.cpp
  font.cpp
  frame_pipeline.cpp
  frame_sampling.cpp
  gl_context.cpp
  meshes.cpp
  overlay.cpp
  png_io.cpp
  renderer.cpp
  scene_layout.cpp
  trajectory_csv.cpp
  video.cpp
)
target_include_directories(cac_render PUBLIC $<BUILD_INTERFACE:${CAC_INCLUDE_DIR}>)
target_link_libraries(cac_render PUBLIC cac_sim cac_base PRIVATE PkgConfig::OSMESA PNG::PNG $<BUILD_INTERFACE:cac_warnings>)
# Compiled into each binary that links cac_render (an archive member nobody references would
# be dropped by the linker, and LSan finds its hook only in the executable's symbols).
target_sources(cac_render INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.cpp>)
