# render: OSMesa off-screen renderer, PNG frames, video. The only module that includes GL.
add_library(cac_render
  render.cpp
)
target_include_directories(cac_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cac_render PUBLIC cac_sim PRIVATE PkgConfig::OSMESA PNG::PNG cac_warnings)
